#include "Preconditioner.hpp"

#include "DiagonalIncompleteLu.hpp"
#include "DiagonalPreconditioner.hpp"
#include "IncompleteLu.hpp"

#include <stdexcept>

namespace numels::linear {

Index Preconditioner::update(const CsrMatrix& A) {
    matrix_ = &A;
    if (!distributed() && A.patternId() == patternId_ && A.valuesId() == valuesId_) return -1;
    const Index badRow = factorise(A);
    // A failed factorisation is not cached: the next solve tries again.
    patternId_ = badRow < 0 ? A.patternId() : 0;
    valuesId_ = badRow < 0 ? A.valuesId() : 0;
    return badRow;
}

std::unique_ptr<Preconditioner> Preconditioner::make(const std::string& name) {
    if (name == "diagonal") return std::make_unique<DiagonalPreconditioner>();
    if (name == "DIC" || name == "DILU") return std::make_unique<DiagonalIncompleteLu>();
    if (name == "ILU0") return std::make_unique<IncompleteLu>();
    throw std::invalid_argument("unknown preconditioner \"" + name + "\"");
}

}  // namespace numels::linear
