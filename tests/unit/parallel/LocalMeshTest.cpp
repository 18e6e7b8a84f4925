// Local meshes of a distributed run, every rank's built in one process: the
// owned cells cover the mesh once, every local cell and face is the global
// one, the halo lists of two ranks agree, and a face sum is the serial one on
// every owned cell.
#include "PartitionTestSupport.hpp"

#include "InputError.hpp"
#include "fvm/FluxSums.hpp"
#include "parallel/LocalMesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

namespace numels::parallel {
namespace {

using test::decompose;
using test::periodicBox;

struct Split {
    std::vector<int> ranks;
    std::vector<std::unique_ptr<mesh::PolyMesh>> local;
};

Split split(const mesh::PolyMesh& mesh, const std::string& method, int n) {
    Split s;
    s.ranks = decompose(mesh, method, n);
    for (int r = 0; r < n; ++r) s.local.push_back(localMesh(mesh, s.ranks, r, n, nullptr));
    return s;
}

// A smooth velocity's face flux U(Cf).Sf on a mesh.
std::vector<double> smoothFlux(const mesh::PolyMesh& mesh) {
    std::vector<double> flux(static_cast<std::size_t>(mesh.nFaces()));
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        const Vec3& x = mesh.geometry().Cf[f];
        const Vec3 U(std::sin(3 * x.y()) + x.z(), x.x() * x.x(), std::cos(2 * x.x() + x.y()));
        flux[f] = U.dot(mesh.geometry().Sf[f]);
    }
    return flux;
}

class LocalMeshOn : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(LocalMeshOn, OwnedCellsCoverTheMeshOnceWithTheirGeometry) {
    const auto [method, n] = GetParam();
    const auto mesh = periodicBox();
    const Split s = split(*mesh, method, n);
    std::vector<int> owners(static_cast<std::size_t>(mesh->nCells()), 0);
    for (int r = 0; r < n; ++r) {
        const auto& local = *s.local[r];
        const auto& part = *local.partition();
        EXPECT_EQ(part.nGlobalCells, mesh->nCells());
        for (Index c = 0; c < local.nCells(); ++c) {
            const Index g = part.globalCell[c];
            if (c < part.nOwnedCells) {
                ++owners[g];
                EXPECT_EQ(s.ranks[g], r);
            } else
                EXPECT_NE(s.ranks[g], r);
            EXPECT_NEAR(local.geometry().V[c], mesh->geometry().V[g], 1e-14 * mesh->geometry().V[g]);
            EXPECT_LT((local.geometry().C[c] - mesh->geometry().C[g]).norm(), 1e-13);
        }
        ASSERT_EQ(local.patches().size(), mesh->patches().size() + (n > 1 ? 1 : 0));
        for (std::size_t p = 0; p < mesh->patches().size(); ++p)
            EXPECT_EQ(local.patches()[p].name, mesh->patches()[p].name);
    }
    for (Index g = 0; g < mesh->nCells(); ++g) EXPECT_EQ(owners[g], 1) << "cell " << g;
}

TEST_P(LocalMeshOn, HaloListsOfTwoRanksAgree) {
    const auto [method, n] = GetParam();
    const auto mesh = periodicBox();
    const Split s = split(*mesh, method, n);
    // (from, to) -> global cells in the order sent / received
    std::map<std::pair<int, int>, std::vector<Index>> sent, received;
    std::vector<int> ghostsFilled(static_cast<std::size_t>(n), 0);
    for (int r = 0; r < n; ++r) {
        const auto& part = *s.local[r]->partition();
        for (const auto& nb : part.neighbours) {
            for (const Index c : nb.send) {
                EXPECT_LT(c, part.nOwnedCells);
                sent[{r, nb.rank}].push_back(part.globalCell[c]);
            }
            for (const Index c : nb.receive) {
                EXPECT_GE(c, part.nOwnedCells);
                EXPECT_EQ(s.ranks[part.globalCell[c]], nb.rank);
                received[{nb.rank, r}].push_back(part.globalCell[c]);
                ++ghostsFilled[r];
            }
        }
        EXPECT_EQ(ghostsFilled[r], s.local[r]->nCells() - part.nOwnedCells) << "every ghost has an owner";
    }
    EXPECT_EQ(sent, received);
}

TEST_P(LocalMeshOn, NetOutflowOfOwnedCellsIsTheSerialOne) {
    const auto [method, n] = GetParam();
    const auto mesh = periodicBox();
    std::vector<double> serial(static_cast<std::size_t>(mesh->nCells()));
    fvm::netOutflow(*mesh, smoothFlux(*mesh), serial);
    const Split s = split(*mesh, method, n);
    for (int r = 0; r < n; ++r) {
        const auto& local = *s.local[r];
        std::vector<double> div(static_cast<std::size_t>(local.nCells()));
        fvm::netOutflow(local, smoothFlux(local), div);
        for (Index c = 0; c < local.nOwnedCells(); ++c)
            EXPECT_NEAR(div[c], serial[local.partition()->globalCell[c]], 1e-14) << "rank " << r << " cell " << c;
    }
}

INSTANTIATE_TEST_SUITE_P(Decompositions, LocalMeshOn,
                         ::testing::Combine(::testing::Values(std::string("\"metis\""),
                                                              std::string(R"({"type": "simple"})")),
                                            ::testing::Values(1, 2, 3, 4)));

TEST(LocalMesh, SeventeenBlockDamBreakMeshKeepsItsFaceSumsOnEveryRank) {
    const Dict caseDict = Dict::readFile(std::filesystem::path(NUMELS_SOURCE_DIR) / "cases" / "damBreak3D" / "case.json");
    const auto mesh = registry::Registry<mesh::MeshSource>::instance().create({"."}, caseDict.sub("mesh"))->build();
    std::vector<double> serial(static_cast<std::size_t>(mesh->nCells()));
    fvm::netOutflow(*mesh, smoothFlux(*mesh), serial);
    for (const int n : {2, 3, 4}) {
        const Split s = split(*mesh, "\"metis\"", n);
        Index owned = 0;
        for (int r = 0; r < n; ++r) {
            const auto& local = *s.local[r];
            owned += local.nOwnedCells();
            std::vector<double> div(static_cast<std::size_t>(local.nCells()));
            fvm::netOutflow(local, smoothFlux(local), div);
            for (Index c = 0; c < local.nOwnedCells(); ++c)
                ASSERT_NEAR(div[c], serial[local.partition()->globalCell[c]], 1e-13) << n << " ranks, rank " << r;
        }
        EXPECT_EQ(owned, mesh->nCells());
    }
}

TEST(LocalMesh, CyclicPairAcrossRanksIsAnInternalFaceOnBoth) {
    const auto mesh = periodicBox();
    // Slabs across z: the periodic faces z = 0 | z = 0.4 join ranks 0 and 1.
    const auto ranks = decompose(*mesh, R"({"type": "simple", "n": [1, 1, 2]})", 2);
    for (int r = 0; r < 2; ++r) {
        const auto local = localMesh(*mesh, ranks, r, 2, nullptr);
        EXPECT_GT(local->cyclic().faces.size(), 0u) << "rank " << r;
        for (std::size_t k = 0; k < local->cyclic().faces.size(); ++k)
            EXPECT_NEAR(std::abs(local->cyclic().shift[k].z()), 0.4, 1e-12);
    }
}

TEST(LocalMesh, RankWithoutCellsIsAnInputError) {
    const auto mesh = periodicBox();
    std::vector<int> ranks(static_cast<std::size_t>(mesh->nCells()), 0);
    try {
        localMesh(*mesh, ranks, 0, 3, nullptr);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("rank 1 of 3 owns no cells"), std::string::npos) << e.what();
    }
}

TEST(Decomposition, SimpleRejectsSlabsThatDoNotMakeTheRanks) {
    const auto mesh = periodicBox();
    try {
        decompose(*mesh, R"({"type": "simple", "n": [2, 2, 1]})", 3);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("2 x 2 x 1 slabs for 3 ranks"), std::string::npos) << e.what();
    }
}

TEST(Decomposition, MetisBalancesCellsWithinItsImbalance) {
    const auto mesh = periodicBox();
    for (const int n : {2, 4}) {
        const auto ranks = decompose(*mesh, "\"metis\"", n);
        std::vector<int> count(static_cast<std::size_t>(n), 0);
        for (const int r : ranks) ++count[static_cast<std::size_t>(r)];
        const double mean = static_cast<double>(mesh->nCells()) / n;
        for (const int c : count) EXPECT_LE(c, 1.05 * mean + 1);
    }
}

}  // namespace
}  // namespace numels::parallel
