# Motions of the body-attached mesh (family motion): prescribed and SDA (fixed and rigidBody6DoF are in the core).
numels_add_plugin(NAME motion FAMILY motion INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES PrescribedMeshMotion.cpp ShipDesignAnalysisMotion.cpp)
