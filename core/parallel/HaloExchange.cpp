#include "parallel/HaloExchange.hpp"

#include "mesh/PolyMesh.hpp"

#include <stdexcept>
#include <string>

namespace numels::parallel {

HaloExchange::HaloExchange(const mesh::PolyMesh& mesh)
    : partition_(mesh.partition()), communicator_(&mesh.communicator()), nCells_(mesh.nCells()) {
    if (!partition_) return;
    std::size_t nSend = 0, nReceive = 0;
    for (const auto& n : partition_->neighbours) {
        nSend += n.send.size();
        nReceive += n.receive.size();
    }
    send_.resize(3 * nSend);
    receive_.resize(3 * nReceive);
    transfers_.resize(partition_->neighbours.size());
}

template <int N> void HaloExchange::exchange(double* values) {
    std::size_t s = 0, r = 0;
    for (std::size_t i = 0; i < partition_->neighbours.size(); ++i) {
        const auto& n = partition_->neighbours[i];
        const std::size_t s0 = s, r0 = r;
        for (const Index c : n.send)
            for (int k = 0; k < N; ++k) send_[s++] = values[N * c + k];
        r += N * n.receive.size();
        transfers_[i] = {n.rank, std::span<const double>(send_.data() + s0, s - s0),
                         std::span<double>(receive_.data() + r0, r - r0)};
    }
    communicator_->exchange(transfers_);
    r = 0;
    for (const auto& n : partition_->neighbours)
        for (const Index c : n.receive)
            for (int k = 0; k < N; ++k) values[N * c + k] = receive_[r++];
}

void HaloExchange::update(std::span<double> values) {
    if (!partition_) return;
    if (static_cast<Index>(values.size()) != nCells_)
        throw std::invalid_argument("HaloExchange: " + std::to_string(values.size()) + " values for " +
                                    std::to_string(nCells_) + " cells");
    exchange<1>(values.data());
}

void HaloExchange::update(std::span<Vec3> values) {
    if (!partition_) return;
    if (static_cast<Index>(values.size()) != nCells_)
        throw std::invalid_argument("HaloExchange: " + std::to_string(values.size()) + " values for " +
                                    std::to_string(nCells_) + " cells");
    static_assert(sizeof(Vec3) == 3 * sizeof(double));
    exchange<3>(values.front().data());
}

}  // namespace numels::parallel
