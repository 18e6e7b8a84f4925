#include "linear/OwnedRows.hpp"

#include "linear/VectorOps.hpp"
#include "mesh/PolyMesh.hpp"

namespace numels::linear {

void OwnedRows::prepare(const CsrMatrix& A) {
    size_ = static_cast<std::size_t>(A.nOwnedRows());
    communicator_ = &A.communicator();
    if (!A.partition()) {
        halo_.reset();
        haloPattern_ = 0;
    } else if (haloPattern_ != A.patternId()) {
        halo_ = std::make_unique<parallel::HaloExchange>(*A.mesh());
        haloPattern_ = A.patternId();
    }
}

void OwnedRows::exchange(std::span<double> v) {
    if (halo_) halo_->update(v);
}

double OwnedRows::dot(std::span<const double> a, std::span<const double> b) const {
    return communicator_->sum(linear::dot(owned(a), owned(b)));
}

double OwnedRows::sumMag(std::span<const double> a) const { return communicator_->sum(linear::sumMag(owned(a))); }

}  // namespace numels::linear
