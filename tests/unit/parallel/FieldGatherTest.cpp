// Whole-mesh arrays from a distributed run's local fields and back, run by
// mpirun on 1, 2 and 4 ranks: cell values by global cell, a face flux in the
// global orientation, and a scatter that fills ghosts and faces as the local
// mesh computes them.
#include "PartitionTestSupport.hpp"

#include "parallel/Communicator.hpp"
#include "parallel/FieldGather.hpp"
#include "parallel/LocalMesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace numels::parallel {
namespace {

double cellValue(Index g) { return 0.25 * static_cast<double>(g) - 3.0; }

std::vector<double> flux(const mesh::PolyMesh& mesh) {
    std::vector<double> F(static_cast<std::size_t>(mesh.nFaces()));
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        const Vec3& x = mesh.geometry().Cf[f];
        F[f] = Vec3(1.0 + x.y(), -2.0 * x.x(), 0.5 + x.z() * x.x()).dot(mesh.geometry().Sf[f]);
    }
    return F;
}

struct Fixture {
    std::unique_ptr<mesh::PolyMesh> whole, local;
};

Fixture split() {
    Fixture f;
    f.whole = test::periodicBox();
    f.local = localMesh(*f.whole, test::decompose(*f.whole, "\"metis\"", world().size()), world());
    return f;
}

TEST(FieldGather, CellsArriveOnRankZeroInGlobalOrder) {
    const auto [whole, local] = split();
    const auto& part = *local->partition();
    std::vector<double> s(static_cast<std::size_t>(local->nCells())), v(3 * s.size());
    for (Index c = 0; c < local->nCells(); ++c) {
        s[c] = cellValue(part.globalCell[c]);
        for (int k = 0; k < 3; ++k) v[3 * c + k] = k * 10.0 + cellValue(part.globalCell[c]);
    }
    const FieldGather gather(*local);
    const auto S = gather.cells(s), V = gather.cells(v, 3);
    if (!world().master()) {
        EXPECT_TRUE(S.empty());
        return;
    }
    ASSERT_EQ(S.size(), static_cast<std::size_t>(whole->nCells()));
    for (Index g = 0; g < whole->nCells(); ++g) {
        EXPECT_EQ(S[g], cellValue(g));
        for (int k = 0; k < 3; ++k) EXPECT_EQ(V[3 * g + k], k * 10.0 + cellValue(g));
    }
}

TEST(FieldGather, FluxArrivesInTheGlobalOrientation) {
    const auto [whole, local] = split();
    const FieldGather gather(*local);
    const auto F = gather.faces(flux(*local), true);
    const auto A = gather.faces(local->geometry().magSf, false);
    if (!world().master()) return;
    const auto expected = flux(*whole);
    ASSERT_EQ(F.size(), expected.size());
    for (Index f = 0; f < whole->nFaces(); ++f) {
        EXPECT_NEAR(F[f], expected[f], 1e-14) << "face " << f;
        EXPECT_NEAR(A[f], whole->geometry().magSf[f], 1e-15) << "face " << f;
    }
}

TEST(FieldGather, ScatterFillsGhostsAndFacesAsTheLocalMeshHasThem) {
    const auto [whole, local] = split();
    const FieldGather gather(*local);
    std::vector<double> S, F;
    if (world().master()) {
        for (Index g = 0; g < whole->nCells(); ++g) S.push_back(cellValue(g));
        F = flux(*whole);
    }
    std::vector<double> s(static_cast<std::size_t>(local->nCells())), phi(static_cast<std::size_t>(local->nFaces()));
    gather.scatterCells(S, s);
    gather.scatterFaces(F, phi, true);
    for (Index c = 0; c < local->nCells(); ++c) EXPECT_EQ(s[c], cellValue(local->partition()->globalCell[c]));
    const auto expected = flux(*local);
    for (Index f = 0; f < local->nFaces(); ++f)
        if (local->partition()->globalFace[f] >= 0) {
            EXPECT_NEAR(phi[f], expected[f], 1e-14) << "face " << f;
        }
}

}  // namespace
}  // namespace numels::parallel
