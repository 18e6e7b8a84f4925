numels_add_plugin(NAME functions FAMILY function INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES FieldSampler.cpp Probes.cpp LineSample.cpp Residuals.cpp SurfaceFieldValue.cpp OnMaster.cpp MasterHistory.cpp
          OwnedFaces.cpp OwnedPointCells.cpp
          ScalarFieldKey.cpp PhaseVolume.cpp InterfaceFront.cpp LineCrossing.cpp InterfaceHeight.cpp Forces.cpp YPlus.cpp Hydrostatics.cpp)
