#include "parallel/FieldGather.hpp"

#include "mesh/PolyMesh.hpp"
#include "parallel/Communicator.hpp"

#include <stdexcept>
#include <string>

namespace numels::parallel {

namespace {
void checkSize(std::size_t size, std::size_t expected, const char* what) {
    if (size != expected)
        throw std::invalid_argument(std::string("FieldGather: ") + std::to_string(size) + " " + what + " values, " +
                                    std::to_string(expected) + " expected");
}
}  // namespace

FieldGather::FieldGather(const mesh::PolyMesh& mesh)
    : partition_(mesh.partition()), communicator_(&mesh.communicator()), nCells_(mesh.nCells()),
      nFaces_(mesh.nFaces()) {
    if (!partition_) return;
    const Index nOwned = partition_->nOwnedCells;
    std::vector<Index> globalFaces;
    for (Index f = 0; f < mesh.nFaces(); ++f) {
        if (partition_->globalFace[f] < 0) continue;
        const bool internal = f < mesh.nInternalFaces();
        const Index globalOwner = internal && partition_->faceFlipped[f] ? mesh.neighbour()[f] : mesh.owner()[f];
        if (globalOwner >= nOwned) continue;
        faces_.push_back(f);
        globalFaces.push_back(partition_->globalFace[f]);
    }
    const std::span<const Index> ownedCells(partition_->globalCell.data(), static_cast<std::size_t>(nOwned));
    cellOrder_ = communicator_->gatherValues<Index>(ownedCells, 0);
    faceOrder_ = communicator_->gatherValues<Index>(globalFaces, 0);
    if (communicator_->master()) {
        checkSize(cellOrder_.size(), static_cast<std::size_t>(partition_->nGlobalCells), "gathered cell");
        checkSize(faceOrder_.size(), static_cast<std::size_t>(partition_->nGlobalFaces), "gathered face");
    }
}

std::vector<double> FieldGather::assemble(const std::vector<double>& sent, const std::vector<Index>& order,
                                          std::size_t size, int components) const {
    const auto all = communicator_->gatherValues<double>(sent, 0);
    std::vector<double> global;
    if (!communicator_->master()) return global;
    global.resize(size * static_cast<std::size_t>(components));
    for (std::size_t i = 0; i < order.size(); ++i)
        for (int k = 0; k < components; ++k)
            global[components * static_cast<std::size_t>(order[i]) + k] = all[components * i + k];
    return global;
}

std::vector<double> FieldGather::cells(std::span<const double> local, int components) const {
    checkSize(local.size(), static_cast<std::size_t>(nCells_ * components), "cell");
    if (!partition_) return {local.begin(), local.end()};
    const std::size_t nOwned = static_cast<std::size_t>(partition_->nOwnedCells);
    const std::vector<double> sent(local.begin(), local.begin() + nOwned * components);
    return assemble(sent, cellOrder_, static_cast<std::size_t>(partition_->nGlobalCells), components);
}

std::vector<double> FieldGather::faces(std::span<const double> local, bool oriented) const {
    checkSize(local.size(), static_cast<std::size_t>(nFaces_), "face");
    if (!partition_) return {local.begin(), local.end()};
    std::vector<double> sent;
    sent.reserve(faces_.size());
    for (const Index f : faces_) sent.push_back(oriented && partition_->faceFlipped[f] ? -local[f] : local[f]);
    return assemble(sent, faceOrder_, static_cast<std::size_t>(partition_->nGlobalFaces), 1);
}

void FieldGather::scatterCells(std::span<const double> global, std::span<double> local, int components) const {
    checkSize(local.size(), static_cast<std::size_t>(nCells_ * components), "cell");
    if (!partition_) {
        checkSize(global.size(), local.size(), "whole-mesh cell");
        std::copy(global.begin(), global.end(), local.begin());
        return;
    }
    std::vector<double> all(static_cast<std::size_t>(partition_->nGlobalCells * components));
    if (communicator_->master()) {
        checkSize(global.size(), all.size(), "whole-mesh cell");
        std::copy(global.begin(), global.end(), all.begin());
    }
    communicator_->broadcast(std::as_writable_bytes(std::span<double>(all)), 0);
    for (Index c = 0; c < nCells_; ++c)
        for (int k = 0; k < components; ++k)
            local[components * c + k] = all[components * static_cast<std::size_t>(partition_->globalCell[c]) + k];
}

void FieldGather::scatterFaces(std::span<const double> global, std::span<double> local, bool oriented) const {
    checkSize(local.size(), static_cast<std::size_t>(nFaces_), "face");
    if (!partition_) {
        checkSize(global.size(), local.size(), "whole-mesh face");
        std::copy(global.begin(), global.end(), local.begin());
        return;
    }
    std::vector<double> all(static_cast<std::size_t>(partition_->nGlobalFaces));
    if (communicator_->master()) {
        checkSize(global.size(), all.size(), "whole-mesh face");
        std::copy(global.begin(), global.end(), all.begin());
    }
    communicator_->broadcast(std::as_writable_bytes(std::span<double>(all)), 0);
    for (Index f = 0; f < nFaces_; ++f) {
        const Index g = partition_->globalFace[f];
        if (g < 0) continue;
        local[f] = oriented && partition_->faceFlipped[f] ? -all[g] : all[g];
    }
}

}  // namespace numels::parallel
