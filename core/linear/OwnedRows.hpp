#pragma once
// What a Krylov solver needs to iterate on the owned rows of a distributed
// matrix (linear/CsrMatrix.hpp): the row count, ghost values of a vector
// before a product (halo exchange), and dot products and residual sums over
// the owned rows of every rank. For a whole matrix these are the plain serial
// loops, so a serial run computes exactly what it did before.
//   rows.prepare(A);
//   rows.exchange(p);  A.multiply(p, w);
//   const double wp = rows.dot(w, p);
#include "Export.hpp"
#include "linear/CsrMatrix.hpp"
#include "parallel/HaloExchange.hpp"

#include <memory>
#include <span>

namespace numels::linear {

class NUMELS_API OwnedRows {
public:
    /// Set up for A (a new halo only when A's pattern changed).
    void prepare(const CsrMatrix& A);
    /// The owned rows of the last prepare().
    std::size_t size() const { return size_; }
    /// The first size() values of v.
    std::span<const double> owned(std::span<const double> v) const { return v.first(size_); }
    std::span<double> owned(std::span<double> v) const { return v.first(size_); }

    /// Ghost entries of v from their owners (nothing on a whole matrix).
    void exchange(std::span<double> v);
    /// sum a_i b_i and sum |a_i| over the owned rows of every rank.
    double dot(std::span<const double> a, std::span<const double> b) const;
    double sumMag(std::span<const double> a) const;
    /// The communicator of A.
    const parallel::Communicator& communicator() const { return *communicator_; }

private:
    std::size_t size_ = 0;
    const parallel::Communicator* communicator_ = &parallel::serial();
    std::unique_ptr<parallel::HaloExchange> halo_;
    std::uint64_t haloPattern_ = 0;
};

}  // namespace numels::linear
