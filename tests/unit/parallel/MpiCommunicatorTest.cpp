// The mpi communicator and the halo exchange, run by mpirun on 1, 2 and 4
// ranks (CTest parallel.mpi.ranksN): reductions and gathers give the known
// totals, and after an exchange every ghost holds its owner's value.
#include "PartitionTestSupport.hpp"

#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/HaloExchange.hpp"
#include "parallel/LocalMesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>

namespace numels::parallel {
namespace {

TEST(MpiCommunicator, StartedByTheLauncher) {
    EXPECT_TRUE(launchedByMpi());
    EXPECT_NE(world().native(), nullptr);
}

TEST(MpiCommunicator, ReductionsGiveTheTotalsOfEveryRank) {
    const auto& comm = world();
    const int n = comm.size(), r = comm.rank();
    EXPECT_EQ(comm.sum(static_cast<double>(r + 1)), n * (n + 1) / 2.0);
    EXPECT_EQ(comm.sum(std::int64_t{1} << 40), static_cast<std::int64_t>(n) << 40);
    EXPECT_EQ(comm.max(static_cast<double>(r)), n - 1.0);
    EXPECT_EQ(comm.min(static_cast<double>(r)), 0.0);
    EXPECT_EQ(comm.any(r == n - 1), true);
    EXPECT_EQ(comm.any(false), false);
    std::vector<double> many{1.0 * r, 2.0, -1.0 * r};
    comm.sum(many);
    EXPECT_EQ(many[1], 2.0 * n);
    EXPECT_EQ(many[0], -many[2]);
}

TEST(MpiCommunicator, GatherConcatenatesInRankOrder) {
    const auto& comm = world();
    std::vector<Index> mine(static_cast<std::size_t>(comm.rank() + 1), comm.rank());
    const auto all = comm.gatherValues<Index>(mine, 0);
    if (comm.rank() != 0) {
        EXPECT_TRUE(all.empty());
        return;
    }
    std::size_t k = 0;
    for (int q = 0; q < comm.size(); ++q)
        for (int i = 0; i <= q; ++i) EXPECT_EQ(all.at(k++), q);
    EXPECT_EQ(k, all.size());
}

TEST(HaloExchange, GhostsGetTheirOwnersValues) {
    const auto& comm = world();
    const auto mesh = test::periodicBox();
    const auto ranks = test::decompose(*mesh, "\"metis\"", comm.size());
    const auto local = localMesh(*mesh, ranks, comm);
    const auto& part = *local->partition();
    auto value = [](Index g) { return 1.0 + 0.5 * static_cast<double>(g); };
    std::vector<double> s(static_cast<std::size_t>(local->nCells()), std::numeric_limits<double>::quiet_NaN());
    std::vector<Vec3> v(s.size(), Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
    for (Index c = 0; c < part.nOwnedCells; ++c) {
        s[c] = value(part.globalCell[c]);
        v[c] = Vec3(value(part.globalCell[c]), -1.0, 2.0 * value(part.globalCell[c]));
    }
    HaloExchange halo(*local);
    halo.update(s);
    halo.update(v);
    for (Index c = 0; c < local->nCells(); ++c) {
        EXPECT_EQ(s[c], value(part.globalCell[c])) << "cell " << c;
        EXPECT_EQ(v[c], Vec3(value(part.globalCell[c]), -1.0, 2.0 * value(part.globalCell[c]))) << "cell " << c;
    }
}

TEST(HaloExchange, OwnedVolumesSumToTheMesh) {
    const auto& comm = world();
    const auto mesh = test::periodicBox();
    const auto local = localMesh(*mesh, test::decompose(*mesh, "\"metis\"", comm.size()), comm);
    double mine = 0.0;
    for (Index c = 0; c < local->nOwnedCells(); ++c) mine += local->geometry().V[c];
    EXPECT_NEAR(local->communicator().sum(mine), 1.0 * 0.6 * 0.4, 1e-14);
}

}  // namespace
}  // namespace numels::parallel
