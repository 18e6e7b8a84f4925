numels_add_plugin(NAME boundary FAMILY boundary INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES FixedValue.cpp OscillatingFixedValue.cpp ZeroGradient.cpp InletOutlet.cpp Empty.cpp Symmetry.cpp NoSlip.cpp
          Slip.cpp PrghPressure.cpp FixedFluxPressure.cpp PressureInletOutletVelocity.cpp StillWaterAlpha.cpp
          InflowAlpha.cpp WetFaceArea.cpp WaveAlpha.cpp WaveVelocity.cpp)
