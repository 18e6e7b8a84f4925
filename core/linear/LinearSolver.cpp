#include "linear/LinearSolver.hpp"

#include "InputError.hpp"
#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"
#include "registry/RegistryImpl.hpp"

#include <cmath>
#include <stdexcept>

template class numels::registry::Registry<numels::linear::LinearSolver>;

namespace {
// Created at load time so that `numels list` shows the family even when empty.
[[maybe_unused]] const auto& announced = numels::registry::Registry<numels::linear::LinearSolver>::instance();
}  // namespace

namespace numels::linear {

std::unique_ptr<LinearSolver> makeLinearSolver(const std::string& equation, const Dict& settings,
                                               const mesh::PolyMesh& mesh) {
    const auto& family = registry::Registry<LinearSolver>::instance();
    auto solver = family.create({equation}, settings);
    if (mesh.partition() && !solver->distributed()) {
        std::string others;
        for (const auto& name : family.names()) try {
                if (family.create({equation}, Dict::fromJson(name, "(probe)"))->distributed())
                    others += (others.empty() ? "" : ", ") + name;
            } catch (const std::exception&) {  // a solver that needs more than its name is left out
            }
        const std::string type = registry::typeOf(settings, "linear solver");
        const Dict where = settings.isString() ? settings : settings.sub("type");
        where.fail("the " + type + " solver works on one process only, and this run is on " +
                   std::to_string(mesh.communicator().size()) + " MPI ranks; choose one that runs distributed: " +
                   others + " (pcg with \"preconditioner\": \"AMG\" for a pressure)");
    }
    return solver;
}

void LinearSolver::checkSizes(const CsrMatrix& A, std::span<const double> b, std::span<const double> x) const {
    if (static_cast<Index>(b.size()) != A.nRows() || static_cast<Index>(x.size()) != A.nRows())
        throw std::invalid_argument("linear solver for equation " + equation_ + ": b and x have " +
                                    std::to_string(b.size()) + " and " + std::to_string(x.size()) +
                                    " values for a matrix of " + std::to_string(A.nRows()) + " rows");
    if (A.nOwnedRows() != A.nRows() && !distributed())
        throw RunError("linear solver for equation " + equation_ +
                       " does not run distributed yet; in a run on several ranks use pcg, bicgstab or amg");
}

void LinearSolver::fail(std::string_view solver, const std::string& what) const {
    throw RunError("linear solver " + std::string(solver) + " for equation " + equation_ + ": " + what);
}

void LinearSolver::checkFinite(std::string_view solver, double residual) const {
    if (!std::isfinite(residual))
        fail(solver, "the residual is not finite (NaN or Inf in the matrix, the right-hand side or the initial guess)");
}

}  // namespace numels::linear
