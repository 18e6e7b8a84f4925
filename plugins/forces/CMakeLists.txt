# External loads on bodies (family force): thruster, spring, damper, constantForce, constantMoment,
# torsionalSpring, torsionalDamper, timeSeries.
numels_add_plugin(NAME forces FAMILY force INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES Thruster.cpp Spring.cpp Damper.cpp ConstantLoad.cpp TorsionalSpring.cpp TorsionalDamper.cpp TimeSeriesLoad.cpp)
