#include "DiffusionTestSupport.hpp"

#include "dictionary/Dict.hpp"
#include "fvm/GradientScheme.hpp"
#include "fvm/Laplacian.hpp"
#include "mesh/PolyMesh.hpp"

#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace numels::test {

namespace {
const double pi = std::numbers::pi;
fields::FieldStore& noFields() {
    static fields::FieldStore store;
    return store;
}
}  // namespace

FunctionValue::FunctionValue(const fields::PatchContext& context, const Function& exact)
    : fields::PatchField<double>(context) {
    const auto& g = mesh_.geometry();
    for (Index i = 0; i < size(); ++i) values_[i] = exact(g.Cf[patch().start + i]);
}

void FunctionValue::valueCoeffs(std::span<double> internal, std::span<double> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        internal[i] = 0.0;
        boundary[i] = values_[i];
    }
}

void FunctionValue::gradientCoeffs(std::span<double> internal, std::span<double> boundary) const {
    for (Index i = 0; i < size(); ++i) {
        internal[i] = -deltaCoeff(i);
        boundary[i] = deltaCoeff(i) * values_[i];
    }
}

std::unique_ptr<fields::CellField<double>> makeField(const mesh::PolyMesh& mesh, const Function& exact,
                                                     const std::set<std::string>& zeroGradientPatches,
                                                     double initial) {
    auto field = std::make_unique<fields::CellField<double>>("phi", mesh, initial);
    const auto& conditions = registry::Registry<fields::PatchField<double>>::instance();
    for (Index p = 0; p < static_cast<Index>(mesh.patches().size()); ++p) {
        const auto& patch = mesh.patches()[p];
        const fields::PatchContext context{mesh, p, "phi", noFields()};
        if (patch.type == mesh::PatchType::empty)
            field->setBoundary(p, conditions.create(context, Dict::parse(R"("empty")", "case.json")));
        else if (zeroGradientPatches.count(patch.name))
            field->setBoundary(p, conditions.create(context, Dict::parse(R"("zeroGradient")", "case.json")));
        else
            field->setBoundary(p, std::make_unique<FunctionValue>(context, exact));
    }
    field->correctBoundary();
    return field;
}

std::vector<double> cellValues(const mesh::PolyMesh& mesh, const Function& f) {
    std::vector<double> out(mesh.nCells());
    for (Index c = 0; c < mesh.nCells(); ++c) out[c] = f(mesh.geometry().C[c]);
    return out;
}

std::vector<double> faceValues(const mesh::PolyMesh& mesh, const Function& f) {
    std::vector<double> out(mesh.nFaces());
    for (Index i = 0; i < mesh.nFaces(); ++i) out[i] = f(mesh.geometry().Cf[i]);
    return out;
}

double l2Error(const mesh::PolyMesh& mesh, std::span<const double> phi, const Function& exact) {
    double sum = 0, volume = 0;
    for (Index c = 0; c < mesh.nCells(); ++c) {
        const double e = phi[c] - exact(mesh.geometry().C[c]);
        sum += mesh.geometry().V[c] * e * e;
        volume += mesh.geometry().V[c];
    }
    return std::sqrt(sum / volume);
}

struct LduLu::Impl {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
};

LduLu::LduLu(const mesh::PolyMesh& mesh, const fvm::LduSystem& eq) : impl_(std::make_unique<Impl>()) {
    std::vector<Eigen::Triplet<double>> entries;
    for (Index c = 0; c < mesh.nCells(); ++c) entries.emplace_back(c, c, eq.diag[c]);
    for (Index f = 0; f < mesh.nInternalFaces(); ++f) {
        entries.emplace_back(mesh.owner()[f], mesh.neighbour()[f], eq.upper[f]);
        entries.emplace_back(mesh.neighbour()[f], mesh.owner()[f], eq.lower[f]);
    }
    Eigen::SparseMatrix<double> a(mesh.nCells(), mesh.nCells());
    a.setFromTriplets(entries.begin(), entries.end());
    impl_->lu.compute(a);
    if (impl_->lu.info() != Eigen::Success) throw std::runtime_error("LduLu: factorisation failed");
}

LduLu::~LduLu() = default;

std::vector<double> LduLu::solve(std::span<const double> rhs) const {
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(rhs.data(), static_cast<Eigen::Index>(rhs.size()));
    const Eigen::VectorXd x = impl_->lu.solve(b);
    return {x.data(), x.data() + x.size()};
}

Problem sineProblem() {
    Problem p;
    p.exact = [](const Vec3& x) { return std::sin(pi * x.x()) * std::sin(pi * x.y()) + std::exp(x.x()) * std::cos(x.y()); };
    // exp(x) cos(y) is harmonic.
    p.source = [](const Vec3& x) { return 2 * pi * pi * std::sin(pi * x.x()) * std::sin(pi * x.y()); };
    return p;
}

Problem variableGammaProblem() {
    Problem p = sineProblem();
    p.gamma = [](const Vec3& x) { return 1.0 + 0.5 * x.x() * x.x() + 0.25 * x.y(); };
    p.source = [](const Vec3& x) {
        const double s = std::sin(pi * x.x()) * std::sin(pi * x.y());
        const double dx = pi * std::cos(pi * x.x()) * std::sin(pi * x.y()) + std::exp(x.x()) * std::cos(x.y());
        const double dy = pi * std::sin(pi * x.x()) * std::cos(pi * x.y()) - std::exp(x.x()) * std::sin(x.y());
        const double gamma = 1.0 + 0.5 * x.x() * x.x() + 0.25 * x.y();
        // -div(gamma grad phi) = -gamma lap(phi) - grad(gamma) . grad(phi)
        return gamma * 2 * pi * pi * s - (x.x() * dx + 0.25 * dy);
    };
    return p;
}

Problem neumannProblem() {
    Problem p;
    p.exact = [](const Vec3& x) { return std::cos(pi * x.x()) * std::exp(x.y()); };
    p.source = [](const Vec3& x) { return (pi * pi - 1.0) * std::cos(pi * x.x()) * std::exp(x.y()); };
    p.zeroGradientPatches = {"left", "right"};
    return p;
}

Problem cosineNeumannProblem() {
    Problem p;
    p.exact = [](const Vec3& x) { return std::cos(pi * x.x()) * std::cos(pi * x.y()); };
    p.source = [](const Vec3& x) { return 2 * pi * pi * std::cos(pi * x.x()) * std::cos(pi * x.y()); };
    p.zeroGradientPatches = {"left", "right", "bottom"};
    return p;
}

Solution solveProblem(const mesh::PolyMesh& mesh, const Problem& problem, fvm::NonOrthogonalCorrection method,
                      const std::string& gradientScheme, int maxCorrectors, bool gradientBoundary) {
    const auto gradient = registry::Registry<fvm::GradientScheme>::instance().create(
        {mesh}, Dict::parse("\"" + gradientScheme + "\"", "case.json"));
    const fvm::Laplacian laplacian(mesh, method, *gradient);
    auto phi = makeField(mesh, problem.exact, problem.zeroGradientPatches);
    const std::vector<double> gamma = faceValues(mesh, problem.gamma);

    // The matrix stays; only the deferred correction changes between solves.
    fvm::LduSystem eq;
    eq.resize(mesh.nCells(), mesh.nInternalFaces());
    laplacian.assembleImplicit(gamma, *phi, eq);
    const auto& g = mesh.geometry();
    for (Index c = 0; c < mesh.nCells(); ++c) eq.source[c] += problem.source(g.C[c]) * g.V[c];
    const LduLu lu(mesh, eq);

    Solution s;
    std::vector<Vec3> grad(mesh.nCells(), Vec3::Zero());
    for (int i = 0; i <= maxCorrectors; ++i) {
        std::vector<double> source = eq.source;
        if (laplacian.split().corrects()) {
            gradient->gradientOf(*phi, grad);
            laplacian.addCorrection(gamma, *phi, grad, source);
        }
        const std::vector<double> next = lu.solve(source);
        double change = 0, scale = 0;
        for (Index c = 0; c < mesh.nCells(); ++c) {
            change = std::max(change, std::abs(next[c] - (*phi)[c]));
            scale = std::max(scale, std::abs(next[c]));
        }
        std::copy(next.begin(), next.end(), phi->data().begin());
        if (gradientBoundary && laplacian.split().corrects())
            phi->correctBoundaryWithGradient(grad);
        else
            phi->correctBoundary();
        s.correctors = i;
        if (!laplacian.split().corrects() || (i > 0 && change <= 1e-12 * std::max(scale, 1.0))) {
            s.converged = true;
            break;
        }
    }
    s.l2Error = l2Error(mesh, phi->values(), problem.exact);
    return s;
}

}  // namespace numels::test
