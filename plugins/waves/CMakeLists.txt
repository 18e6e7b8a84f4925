# Regular waves of the inertial frame (family wave): airy, stokes2.
numels_add_plugin(NAME waves FAMILY wave INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES Airy.cpp Stokes2.cpp)
