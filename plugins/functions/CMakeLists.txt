numels_add_plugin(NAME functions FAMILY function INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES FieldSampler.cpp Probes.cpp LineSample.cpp Residuals.cpp SurfaceFieldValue.cpp Forces.cpp)
