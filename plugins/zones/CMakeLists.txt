# Absorbing and forcing zones (family zone): relaxation, verticalDamping.
numels_add_plugin(NAME zones FAMILY zone INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES Relaxation.cpp VerticalDamping.cpp)
