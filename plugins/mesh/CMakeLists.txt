numels_add_plugin(NAME mesh FAMILY meshSource INSTALL_DIRECTORY ${NUMELS_PLUGIN_INSTALL_DIR}
  SOURCES BlockMesh.cpp BlockAssembly.cpp StructuredBlock.cpp PointBlock.cpp HexBlock.cpp PointMerger.cpp
          OpenFoamMesh.cpp FoamFile.cpp SinusoidalDisplacement.cpp
          HullMesh.cpp HullGridLayout.cpp GradedNodes.cpp WigleyHull.cpp BargeHull.cpp TransomBlock.cpp MirroredBlock.cpp)
