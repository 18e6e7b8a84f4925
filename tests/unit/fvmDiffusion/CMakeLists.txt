# The diffusion operator with non-orthogonal correction and the gradient family
# (core/fvm/Laplacian, NonOrthogonalCorrection, GradientScheme; plugins/gradient),
# verified by manufactured solutions on orthogonal, skewed and distorted meshes; the
# threaded kernels against the serial face loops they replaced (ThreadedKernelTest).
numels_add_unit_test(NAME unit_fvm_diffusion
  SOURCES DiffusionMeshes.cpp DiffusionTestSupport.cpp GradientSchemeTest.cpp LaplacianTest.cpp
    BoundaryCoefficientTest.cpp ZeroGradientTest.cpp FaceReconstructionTest.cpp ThreadedKernelTest.cpp
  LIBRARIES numels_gradient_objects numels_mesh_objects numels_boundary_objects)
# DartMesh.hpp: the non-convex test cells of the mesh tests.
target_include_directories(unit_fvm_diffusion PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/mesh)
