#pragma once
// Test meshes with a non-convex cell, one cell thick (z in [0, 1], every
// boundary face in patch "walls"): the dart A (0,0), B (3,1), C (0,2), D
// (x_D, 1) (reflex at D) and, in the pair, the triangle A, D, C filling its
// notch (faces C-D and D-A internal, owner the dart). For x_D > 1.5 the
// dart's centroid ((3 - x_D^2/3) / (3 - x_D), 1) lies beyond its faces C-D and
// D-A (n . (C_f - C_P) < 0); x_D = 1.5 puts it on them (x_D = 2: (5/3, 1)).
// MeshGeometry puts the dart's centre at x = 1.579 for x_D = 2, not 5/3: the
// centres of its non-convex z faces weight their triangles by |area|, as
// OpenFOAM does; it lies beyond C-D and D-A all the same (n . d = -0.188).
#include "Types.hpp"
#include "mesh/PolyMesh.hpp"

namespace numels::mesh::test {

inline std::vector<Vec3> dartPoints(double xD) {
    std::vector<Vec3> p;
    for (double z : {0.0, 1.0})
        for (const Vec3& q : {Vec3(0, 0, z), Vec3(3, 1, z), Vec3(0, 2, z), Vec3(xD, 1, z)}) p.push_back(q);
    return p;  // A, B, C, D at z = 0 (0-3), then at z = 1 (4-7)
}

/// The dart and the triangle in its notch: faces 0 (C-D) and 1 (D-A) internal.
inline PolyMesh dartPair(double xD = 2.0) {
    CompactList faces;
    faces.append({2, 3, 7, 6});  // C-D, dart -> notch
    faces.append({3, 0, 4, 7});  // D-A, dart -> notch
    faces.append({0, 1, 5, 4});  // A-B
    faces.append({1, 2, 6, 5});  // B-C
    faces.append({0, 3, 2, 1});  // dart, z = 0
    faces.append({4, 5, 6, 7});  // dart, z = 1
    faces.append({2, 0, 4, 6});  // C-A, notch
    faces.append({0, 2, 3});     // notch, z = 0
    faces.append({4, 7, 6});     // notch, z = 1
    return PolyMesh(dartPoints(xD), std::move(faces), {0, 0, 0, 0, 0, 0, 1, 1, 1}, {1, 1},
                    {{"walls", PatchType::wall, 2, 7}});
}

/// The dart alone: faces 0 (C-D) and 1 (D-A) are boundary faces.
inline PolyMesh dartCell(double xD = 2.0) {
    CompactList faces;
    for (std::initializer_list<Index> f : {std::initializer_list<Index>{2, 3, 7, 6}, {3, 0, 4, 7}, {0, 1, 5, 4},
                                           {1, 2, 6, 5}, {0, 3, 2, 1}, {4, 5, 6, 7}})
        faces.append(f);
    return PolyMesh(dartPoints(xD), std::move(faces), std::vector<Index>(6, 0), {}, {{"walls", PatchType::wall, 0, 6}});
}

}  // namespace numels::mesh::test
