numels_add_plugin(NAME regions FAMILY region INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES Box.cpp HalfSpace.cpp Cylinder.cpp Sphere.cpp SinusoidalSurface.cpp)
