// The threaded kernels against the serial face loops they replaced. Each
// cell now gathers the terms of its own faces (fvm::gatherFaces); the old
// loops scattered every face's term to its owner (+) and neighbour (-) in
// face order. The reference scatters are written out here as they were, and
// the gathered results must equal them to the bit on 1, 2 and 3 threads, on
// a distorted 2-D mesh (empty patches) and a distorted 3-D cube, both larger
// than parallel::grain so that the loops really run on several threads.
// Also: parallel::sum gives the same bits for any thread count; the coloured
// Gauss-Seidel sweep of the alpha equation gives the same result for any
// thread count, solves its system, and on a mesh of one chunk is the old
// lexicographic sweep to the bit.
#include "DiffusionMeshes.hpp"
#include "DiffusionTestSupport.hpp"

#include "fvm/ConvectionKernels.hpp"
#include "fvm/FluxSums.hpp"
#include "fvm/GaussGradient.hpp"
#include "fvm/GradientScheme.hpp"
#include "fvm/Laplacian.hpp"
#include "parallel/ThreadReduce.hpp"
#include "parallel/Threads.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace numels {
namespace {

constexpr int threadCounts[] = {1, 2, 3};

/// Sets the thread count for a scope, back to 1 after.
struct ThreadCount {
    explicit ThreadCount(int n) { parallel::setThreadCount(n); }
    ~ThreadCount() { parallel::setThreadCount(1); }
};

std::vector<std::unique_ptr<mesh::PolyMesh>> meshes() {
    std::vector<std::unique_ptr<mesh::PolyMesh>> out;
    out.push_back(test::distortedSquare(72));  // 5 184 cells
    out.push_back(test::distortedCube(18));    // 5 832 cells
    for (const auto& m : out) EXPECT_GT(m->nCells(), parallel::grain);
    return out;
}

std::vector<double> randomValues(std::size_t n, unsigned seed, double lo = -1.0, double hi = 1.0) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<double> v(n);
    for (auto& x : v) x = u(gen);
    return v;
}

/// Index of the first value whose bits differ, or -1.
template <class T> long firstDifference(const std::vector<T>& a, const std::vector<T>& b) {
    if (a.size() != b.size()) return 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::memcmp(&a[i], &b[i], sizeof(T)) != 0) return static_cast<long>(i);
    return -1;
}

// The serial scatters the gathers replaced (as in git history before the threads work).

std::vector<double> scatterNetOutflow(const mesh::PolyMesh& mesh, const std::vector<double>& flux) {
    std::vector<double> div(mesh.nCells(), 0.0);
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        div[mesh.owner()[f]] += flux[f];
        if (f < mesh.nInternalFaces()) div[mesh.neighbour()[f]] -= flux[f];
    }
    return div;
}

std::vector<double> scatterCourant(const mesh::PolyMesh& mesh, const std::vector<double>& flux, double deltaT) {
    std::vector<double> co(mesh.nCells(), 0.0);
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        co[mesh.owner()[f]] += std::abs(flux[f]);
        if (f < mesh.nInternalFaces()) co[mesh.neighbour()[f]] += std::abs(flux[f]);
    }
    for (Index c = 0; c < mesh.nCells(); ++c) co[c] *= 0.5 * deltaT / mesh.geometry().V[c];
    return co;
}

std::vector<Vec3> scatterGaussGradient(const mesh::PolyMesh& mesh, const std::vector<double>& phi,
                                       const std::vector<double>& boundary) {
    const auto& g = mesh.geometry();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Index nInternal = mesh.nInternalFaces();
    std::vector<Vec3> grad(mesh.nCells(), Vec3::Zero());
    for (Index f = 0; f < nInternal; ++f) {
        const double phiF = g.w[f] * phi[own[f]] + (1.0 - g.w[f]) * phi[nei[f]];
        const Vec3 flux = phiF * g.Sf[f];
        grad[own[f]] += flux;
        grad[nei[f]] -= flux;
    }
    for (Index f = nInternal; f < mesh.nFaces(); ++f) grad[own[f]] += boundary[f - nInternal] * g.Sf[f];
    for (Index c = 0; c < mesh.nCells(); ++c) grad[c] /= g.V[c];
    return grad;
}

std::vector<double> scatterConvectiveDivergence(const mesh::PolyMesh& mesh, const std::vector<double>& flux,
                                                const std::vector<double>& phi, const std::vector<double>& beta,
                                                const std::vector<double>& inflow) {
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const Index nInternal = mesh.nInternalFaces();
    std::vector<double> div(mesh.nCells(), 0.0);
    for (Index f = 0; f < nInternal; ++f) {
        const double F = flux[f];
        const Index donor = F >= 0 ? own[f] : nei[f];
        const Index acceptor = F >= 0 ? nei[f] : own[f];
        const double phiF = phi[donor] + beta[f] * (phi[acceptor] - phi[donor]);
        div[own[f]] += F * phiF;
        div[nei[f]] -= F * phiF;
    }
    for (Index f = nInternal; f < mesh.nFaces(); ++f) {
        const double F = flux[f];
        div[own[f]] += F * (F >= 0 ? phi[own[f]] : inflow[f - nInternal]);
    }
    return div;
}

/// Laplacian::assemble as it was: implicit part then the deferred correction.
fvm::LduSystem scatterLaplacian(const fvm::Laplacian& lap, const std::vector<double>& gamma,
                                const fields::CellField<double>& phi, const std::vector<Vec3>& grad, double scale) {
    const auto& mesh = phi.mesh();
    const auto& g = mesh.geometry();
    const auto& own = mesh.owner();
    const auto& nei = mesh.neighbour();
    const auto& a = lap.split().implicitCoeffs();
    const auto& k = lap.split().correctionVectors();
    fvm::LduSystem eq;
    eq.resize(mesh.nCells(), mesh.nInternalFaces());
    for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
        const double c = scale * gamma[f] * a[f];
        eq.diag[own[f]] += c;
        eq.diag[nei[f]] += c;
        eq.upper[f] -= c;
        eq.lower[f] -= c;
    }
    for (Index p = 0; p < static_cast<Index>(mesh.patches().size()); ++p) {
        const auto& patch = mesh.patches()[p];
        if (patch.type == mesh::PatchType::empty) continue;
        std::vector<double> gi(patch.size), gb(patch.size);
        phi.boundary(p).gradientCoeffs(gi, gb);
        for (Index i = 0; i < patch.size; ++i) {
            const Index f = patch.start + i;
            const double c = scale * gamma[f] * g.magSf[f];
            eq.diag[own[f]] -= c * gi[i];
            eq.source[own[f]] += c * gb[i];
        }
    }
    for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
        const Vec3 gradF = g.w[f] * grad[own[f]] + (1.0 - g.w[f]) * grad[nei[f]];
        const double flux = gamma[f] * k[f].dot(gradF);
        eq.source[own[f]] += scale * flux;
        eq.source[nei[f]] -= scale * flux;
    }
    for (Index p = 0; p < static_cast<Index>(mesh.patches().size()); ++p) {
        const auto& patch = mesh.patches()[p];
        if (patch.type == mesh::PatchType::empty || !phi.boundary(p).fixesValue()) continue;
        for (Index f = patch.start; f < patch.start + patch.size; ++f)
            eq.source[own[f]] += scale * (gamma[f] * k[f].dot(grad[own[f]]));
    }
    return eq;
}

/// A rotating flow's flux through every face: u = (0.5 - y, x - 0.5, 0.1).
std::vector<double> rotatingFlux(const mesh::PolyMesh& mesh) {
    const auto& g = mesh.geometry();
    std::vector<double> flux(mesh.nFaces());
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        const Vec3& x = g.Cf[f];
        flux[f] = Vec3(0.5 - x.y(), x.x() - 0.5, 0.1).dot(g.Sf[f]);
    }
    return flux;
}

TEST(ThreadedKernels, FluxSumsGatherEqualsTheFaceScatterToTheBit) {
    for (const auto& mesh : meshes()) {
        const auto flux = randomValues(mesh->nFaces(), 1);
        const auto divRef = scatterNetOutflow(*mesh, flux);
        const auto coRef = scatterCourant(*mesh, flux, 0.01);
        for (int n : threadCounts) {
            SCOPED_TRACE(std::to_string(mesh->nCells()) + " cells, " + std::to_string(n) + " threads");
            const ThreadCount threads(n);
            std::vector<double> div(mesh->nCells(), 7.0), co(mesh->nCells(), 7.0);
            fvm::netOutflow(*mesh, flux, div);
            fvm::cellCourant(*mesh, flux, 0.01, co);
            EXPECT_EQ(firstDifference(div, divRef), -1);
            EXPECT_EQ(firstDifference(co, coRef), -1);
            std::vector<double> work(mesh->nCells());
            EXPECT_EQ(fvm::maxCourant(*mesh, flux, 0.01, work), *std::max_element(coRef.begin(), coRef.end()));
        }
    }
}

TEST(ThreadedKernels, GaussGradientGatherEqualsTheFaceScatterToTheBit) {
    for (const auto& mesh : meshes()) {
        const auto phi = randomValues(mesh->nCells(), 2);
        const auto boundary = randomValues(mesh->nFaces() - mesh->nInternalFaces(), 3);
        const auto ref = scatterGaussGradient(*mesh, phi, boundary);
        for (int n : threadCounts) {
            SCOPED_TRACE(std::to_string(mesh->nCells()) + " cells, " + std::to_string(n) + " threads");
            const ThreadCount threads(n);
            std::vector<Vec3> grad(mesh->nCells(), Vec3::Constant(7.0));
            fvm::gaussGradient(*mesh, phi, boundary, grad);
            EXPECT_EQ(firstDifference(grad, ref), -1);
        }
    }
}

TEST(ThreadedKernels, ConvectiveDivergenceGatherEqualsTheFaceScatterToTheBit) {
    for (const auto& mesh : meshes()) {
        const auto flux = randomValues(mesh->nFaces(), 4);
        const auto phi = randomValues(mesh->nCells(), 5, 0.0, 1.0);
        const auto beta = randomValues(mesh->nInternalFaces(), 6, 0.0, 1.0);
        const auto inflow = randomValues(mesh->nFaces() - mesh->nInternalFaces(), 7, 0.0, 1.0);
        const auto ref = scatterConvectiveDivergence(*mesh, flux, phi, beta, inflow);
        for (int n : threadCounts) {
            SCOPED_TRACE(std::to_string(mesh->nCells()) + " cells, " + std::to_string(n) + " threads");
            const ThreadCount threads(n);
            std::vector<double> div(mesh->nCells(), 7.0);
            fvm::convectiveDivergence(*mesh, flux, phi, beta, inflow, div);
            EXPECT_EQ(firstDifference(div, ref), -1);
        }
    }
}

TEST(ThreadedKernels, LaplacianAssemblyAndApplyEqualTheFaceScatterToTheBit) {
    const test::Problem problem = test::variableGammaProblem();
    for (const auto& mesh : meshes()) {
        const auto gradient = registry::Registry<fvm::GradientScheme>::instance().create(
            {*mesh}, Dict::parse("\"Gauss\"", "x"));
        const fvm::Laplacian lap(*mesh, fvm::NonOrthogonalCorrection::overRelaxed, *gradient);
        // Dirichlet on all but the left patch (2-D) so both kinds of boundary enter.
        auto phi = test::makeField(*mesh, problem.exact, {"left"});
        const auto values = randomValues(mesh->nCells(), 8);
        std::copy(values.begin(), values.end(), phi->values().begin());
        phi->correctBoundary();
        const auto gamma = test::faceValues(*mesh, problem.gamma);
        std::vector<Vec3> grad(mesh->nCells());
        gradient->gradientOf(*phi, grad);
        const auto ref = scatterLaplacian(lap, gamma, *phi, grad, 0.75);
        std::vector<double> faceFlux(mesh->nFaces());
        lap.faceFlux(gamma, *phi, grad, faceFlux);
        const auto applyRef = scatterNetOutflow(*mesh, faceFlux);
        for (int n : threadCounts) {
            SCOPED_TRACE(std::to_string(mesh->nCells()) + " cells, " + std::to_string(n) + " threads");
            const ThreadCount threads(n);
            fvm::LduSystem eq;
            eq.resize(mesh->nCells(), mesh->nInternalFaces());
            lap.assemble(gamma, *phi, grad, eq, 0.75);
            EXPECT_EQ(firstDifference(eq.diag, ref.diag), -1);
            EXPECT_EQ(firstDifference(eq.upper, ref.upper), -1);
            EXPECT_EQ(firstDifference(eq.lower, ref.lower), -1);
            EXPECT_EQ(firstDifference(eq.source, ref.source), -1);
            std::vector<double> result(mesh->nCells());
            lap.apply(gamma, *phi, grad, result);
            EXPECT_EQ(firstDifference(result, applyRef), -1);
            std::vector<double> faceFluxN(mesh->nFaces());
            lap.faceFlux(gamma, *phi, grad, faceFluxN);
            EXPECT_EQ(firstDifference(faceFluxN, faceFlux), -1);
        }
    }
}

TEST(ThreadedKernels, LeastSquaresGradientIsTheSameOnAnyThreadCount) {
    for (const auto& mesh : meshes()) {
        const auto gradient = registry::Registry<fvm::GradientScheme>::instance().create(
            {*mesh}, Dict::parse("\"leastSquares\"", "x"));
        const auto phi = randomValues(mesh->nCells(), 9);
        const auto boundary = randomValues(mesh->nFaces() - mesh->nInternalFaces(), 10);
        std::vector<Vec3> ref(mesh->nCells());
        gradient->gradient(phi, boundary, ref);
        for (int n : threadCounts) {
            SCOPED_TRACE(std::to_string(mesh->nCells()) + " cells, " + std::to_string(n) + " threads");
            const ThreadCount threads(n);
            std::vector<Vec3> grad(mesh->nCells(), Vec3::Constant(7.0));
            gradient->gradient(phi, boundary, grad);
            EXPECT_EQ(firstDifference(grad, ref), -1);
        }
    }
}

TEST(ThreadReduce, SumIsTheSameOnAnyThreadCountAndSerialForOneChunk) {
    // Mixed magnitudes, so that a different order of addition would show.
    auto v = randomValues(300000, 11);
    for (std::size_t i = 0; i < v.size(); i += 7) v[i] *= 1e8;
    const auto term = [&](Index i) { return v[i]; };
    double ref = 0;
    {
        const ThreadCount threads(1);
        ref = parallel::sum(static_cast<Index>(v.size()), term);
    }
    for (int n : {2, 3, 4}) {
        const ThreadCount threads(n);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(parallel::sum(static_cast<Index>(v.size()), term)),
                  std::bit_cast<std::uint64_t>(ref))
            << n << " threads";
    }
    // Up to minChunk items: the plain loop.
    double serial = 0;
    for (Index i = 0; i < parallel::minChunk; ++i) serial += v[i];
    const ThreadCount threads(2);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(parallel::sum(parallel::minChunk, term)),
              std::bit_cast<std::uint64_t>(serial));
    EXPECT_EQ(parallel::sum(0, term), 0.0);
}

TEST(ThreadReduce, MaxPassesOverNaNAndIsMinusInfinityWhenEmpty) {
    auto v = randomValues(100000, 12);
    v[50000] = 5.0;
    v[123] = std::numeric_limits<double>::quiet_NaN();
    for (int n : {1, 2}) {
        const ThreadCount threads(n);
        EXPECT_EQ(parallel::max(static_cast<Index>(v.size()), [&](Index i) { return v[i]; }), 5.0);
    }
    EXPECT_EQ(parallel::max(0, [](Index) { return 1.0; }), -std::numeric_limits<double>::infinity());
}

/// M x for the alpha equation's Jacobian: V/dt x + theta A(beta) x, A from
/// convectiveDivergence with zero inflow (the boundary inflow is no unknown).
std::vector<double> jacobianTimes(const mesh::PolyMesh& mesh, const std::vector<double>& flux,
                                  const std::vector<double>& beta, double deltaT, double theta,
                                  const std::vector<double>& x) {
    std::vector<double> div(mesh.nCells()), inflow(mesh.nFaces() - mesh.nInternalFaces(), 0.0);
    fvm::convectiveDivergence(mesh, flux, x, beta, inflow, div);
    for (Index c = 0; c < mesh.nCells(); ++c) div[c] = mesh.geometry().V[c] / deltaT * x[c] + theta * div[c];
    return div;
}

TEST(ConvectionOperator, ColouredSweepIsTheSameOnAnyThreadCountAndSolvesTheSystem) {
    for (const auto& mesh : meshes()) {
        ASSERT_GT(mesh->nCells(), 4 * fvm::ConvectionOperator::sweepChunk);
        const auto flux = rotatingFlux(*mesh);
        const auto beta = randomValues(mesh->nInternalFaces(), 13, 0.0, 1.0);
        const auto rhs = randomValues(mesh->nCells(), 14);
        const double deltaT = 0.5 / 72, theta = 0.5;
        fvm::ConvectionOperator op;
        op.setPattern(*mesh);
        op.build(*mesh, flux, beta, deltaT, theta);
        std::vector<double> ref(mesh->nCells(), 0.0);
        op.sweep(rhs, ref, 3);
        for (int n : {2, 3}) {
            SCOPED_TRACE(std::to_string(mesh->nCells()) + " cells, " + std::to_string(n) + " threads");
            const ThreadCount threads(n);
            fvm::ConvectionOperator opN;
            opN.setPattern(*mesh);
            opN.build(*mesh, flux, beta, deltaT, theta);
            std::vector<double> x(mesh->nCells(), 0.0);
            opN.sweep(rhs, x, 3);
            EXPECT_EQ(firstDifference(x, ref), -1);
            // Iterated on, the sweeps converge to the solution of M x = rhs.
            opN.sweep(rhs, x, 60);
            const auto Mx = jacobianTimes(*mesh, flux, beta, deltaT, theta, x);
            double residual = 0, scale = 0;
            for (Index c = 0; c < mesh->nCells(); ++c) {
                residual += std::abs(Mx[c] - rhs[c]);
                scale += std::abs(rhs[c]);
            }
            EXPECT_LT(residual / scale, 1e-12);
        }
    }
}

TEST(ConvectionOperator, OneChunkMeshSweepsInCellOrderAsBefore) {
    const auto mesh = test::distortedSquare(30);  // 900 cells: one chunk
    ASSERT_LE(mesh->nCells(), fvm::ConvectionOperator::sweepChunk);
    const auto flux = rotatingFlux(*mesh);
    const auto beta = randomValues(mesh->nInternalFaces(), 15, 0.0, 1.0);
    const auto rhs = randomValues(mesh->nCells(), 16);
    const double deltaT = 0.5 / 30, theta = 0.5;
    const auto& own = mesh->owner();
    const auto& nei = mesh->neighbour();
    const Index nInternal = mesh->nInternalFaces();
    // The old lexicographic symmetric Gauss-Seidel: row entries in face order.
    std::vector<double> diag(mesh->nCells());
    for (Index c = 0; c < mesh->nCells(); ++c) diag[c] = mesh->geometry().V[c] / deltaT;
    const auto toOwner = [&](Index f) { return theta * flux[f] * (flux[f] >= 0 ? 1.0 - beta[f] : beta[f]); };
    const auto toNeighbour = [&](Index f) { return theta * flux[f] * (flux[f] >= 0 ? beta[f] : 1.0 - beta[f]); };
    for (Index f = 0; f < nInternal; ++f) {
        diag[own[f]] += toOwner(f);
        diag[nei[f]] -= toNeighbour(f);
    }
    for (Index f = nInternal; f < mesh->nFaces(); ++f)
        if (flux[f] > 0) diag[own[f]] += theta * flux[f];
    std::vector<double> ref(mesh->nCells(), 0.0);
    const auto relax = [&](Index c) {
        double s = rhs[c];
        for (Index f : mesh->cellFaces()[c]) {
            if (f >= nInternal) continue;
            s -= own[f] == c ? toNeighbour(f) * ref[nei[f]] : -toOwner(f) * ref[own[f]];
        }
        ref[c] = s / diag[c];
    };
    for (int s = 0; s < 2; ++s) {
        for (Index c = 0; c < mesh->nCells(); ++c) relax(c);
        for (Index c = mesh->nCells() - 1; c >= 0; --c) relax(c);
    }
    fvm::ConvectionOperator op;
    op.setPattern(*mesh);
    op.build(*mesh, flux, beta, deltaT, theta);
    std::vector<double> x(mesh->nCells(), 0.0);
    op.sweep(rhs, x, 2);
    EXPECT_EQ(firstDifference(x, ref), -1);
}

}  // namespace
}  // namespace numels
