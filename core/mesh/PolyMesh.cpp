#include "mesh/PolyMesh.hpp"

#include "InputError.hpp"
#include "parallel/Communicator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace numels::mesh {

PolyMesh::PolyMesh(std::vector<Vec3> points, CompactList faces, std::vector<Index> owner, std::vector<Index> neighbour,
                   std::vector<Patch> patches, CyclicFaces cyclic)
    : points_(std::move(points)), faces_(std::move(faces)), owner_(std::move(owner)), neighbour_(std::move(neighbour)),
      patches_(std::move(patches)), cyclic_(std::move(cyclic)) {
    if (!owner_.empty()) nCells_ = *std::max_element(owner_.begin(), owner_.end()) + 1;
    if (!neighbour_.empty()) nCells_ = std::max(nCells_, *std::max_element(neighbour_.begin(), neighbour_.end()) + 1);
    checkTopology();
    buildCellFaces();
    // Patch of each boundary face, for per-face look-ups without a scan.
    boundaryPatch_.assign(static_cast<std::size_t>(nFaces() - nInternalFaces()), -1);
    for (std::size_t i = 0; i < patches_.size(); ++i)
        for (Index f = patches_[i].start; f < patches_[i].start + patches_[i].size; ++f)
            if (f >= nInternalFaces() && f < nFaces()) boundaryPatch_[f - nInternalFaces()] = static_cast<Index>(i);
    geometry_.compute(points_, faces_, owner_, neighbour_, nCells_, cyclic_.faces, cyclic_.shift);
}

void PolyMesh::setPartition(std::shared_ptr<const parallel::MeshPartition> partition) {
    if (partition && static_cast<Index>(partition->globalCell.size()) != nCells_)
        throw std::invalid_argument("PolyMesh::setPartition: " + std::to_string(partition->globalCell.size()) +
                                    " global cell ids for " + std::to_string(nCells_) + " cells");
    partition_ = std::move(partition);
}

const parallel::Communicator& PolyMesh::communicator() const {
    return partition_ && partition_->communicator ? *partition_->communicator : parallel::serial();
}

Index PolyMesh::cyclicIndex(Index face) const {
    const auto it = std::lower_bound(cyclic_.faces.begin(), cyclic_.faces.end(), face);
    return it != cyclic_.faces.end() && *it == face ? static_cast<Index>(it - cyclic_.faces.begin()) : -1;
}

std::span<const Index> PolyMesh::facePoints(Index face, Index cell) const {
    if (face < nInternalFaces() && neighbour_[face] == cell && !cyclic_.empty()) {
        const Index k = cyclicIndex(face);
        if (k >= 0) return cyclic_.neighbourPoints[k];
    }
    return faces_[face];
}

Vec3 PolyMesh::faceCentre(Index face, Index cell) const {
    if (face < nInternalFaces() && neighbour_[face] == cell && !cyclic_.empty()) {
        const Index k = cyclicIndex(face);
        if (k >= 0) return geometry_.Cf[face] + cyclic_.shift[k];
    }
    return geometry_.Cf[face];
}

void PolyMesh::checkTopology() const {
    const Index nF = nFaces();
    if (static_cast<Index>(owner_.size()) != nF)
        throw InputError("mesh: " + std::to_string(owner_.size()) + " owners for " + std::to_string(nF) + " faces");
    if (nInternalFaces() > nF) throw InputError("mesh: more neighbours than faces");
    for (Index f = 0; f < nF; ++f) {
        const auto face = faces_[f];
        if (face.size() < 3) throw InputError("mesh: face " + std::to_string(f) + " has fewer than 3 points");
        for (Index p : face)
            if (p < 0 || p >= nPoints())
                throw InputError("mesh: face " + std::to_string(f) + " refers to point " + std::to_string(p) +
                                 " of " + std::to_string(nPoints()));
        if (owner_[f] < 0) throw InputError("mesh: face " + std::to_string(f) + " has a negative owner");
    }
    if (cyclic_.shift.size() != cyclic_.faces.size() || cyclic_.neighbourPoints.size() != static_cast<Index>(cyclic_.faces.size()))
        throw InputError("mesh: cyclic faces, shifts and neighbour points differ in number");
    for (std::size_t k = 0; k < cyclic_.faces.size(); ++k)
        if (cyclic_.faces[k] < 0 || cyclic_.faces[k] >= nInternalFaces() || (k > 0 && cyclic_.faces[k] <= cyclic_.faces[k - 1]))
            throw InputError("mesh: cyclic face " + std::to_string(cyclic_.faces[k]) +
                             " is not an internal face in increasing order");
    for (Index f = 0; f < nInternalFaces(); ++f) {
        if (neighbour_[f] < 0) throw InputError("mesh: internal face " + std::to_string(f) + " has no neighbour");
        if (owner_[f] >= neighbour_[f])
            throw InputError("mesh: internal face " + std::to_string(f) + " has owner " + std::to_string(owner_[f]) +
                             " >= neighbour " + std::to_string(neighbour_[f]) +
                             " (internal faces must be upper-triangular)");
    }
    Index next = nInternalFaces();
    for (const auto& p : patches_) {
        if (p.size == 0 && p.start <= next) continue;
        if (p.start != next)
            throw InputError("mesh: patch \"" + p.name + "\" starts at face " + std::to_string(p.start) + ", expected " +
                             std::to_string(next) + " (patches must follow the internal faces without gaps)");
        next += p.size;
    }
    if (next != nF)
        throw InputError("mesh: patches cover faces up to " + std::to_string(next) + " of " + std::to_string(nF) +
                         "; every boundary face must be in a patch");
}

void PolyMesh::buildCellFaces() {
    std::vector<Index> count(nCells_ + 1, 0);
    for (Index f = 0; f < nFaces(); ++f) ++count[owner_[f] + 1];
    for (Index f = 0; f < nInternalFaces(); ++f) ++count[neighbour_[f] + 1];
    for (Index c = 0; c < nCells_; ++c) count[c + 1] += count[c];
    std::vector<Index> items(count.back());
    std::vector<Index> fill(count.begin(), count.end() - 1);
    for (Index f = 0; f < nFaces(); ++f) {
        items[fill[owner_[f]]++] = f;
        if (f < nInternalFaces()) items[fill[neighbour_[f]]++] = f;
    }
    cellFaces_ = CompactList();
    cellFaces_.reserve(nCells_, items.size());
    for (Index c = 0; c < nCells_; ++c) {
        std::sort(items.begin() + count[c], items.begin() + count[c + 1]);
        cellFaces_.append(std::span<const Index>(items.data() + count[c], count[c + 1] - count[c]));
    }
}

Index PolyMesh::findPatch(const std::string& name) const {
    for (std::size_t i = 0; i < patches_.size(); ++i)
        if (patches_[i].name == name) return static_cast<Index>(i);
    return -1;
}

Index PolyMesh::patchOfFace(Index face) const {
    if (face < nInternalFaces() || face >= nFaces()) return -1;
    return boundaryPatch_[face - nInternalFaces()];
}

std::vector<std::string> PolyMesh::patchNames() const {
    std::vector<std::string> out;
    for (const auto& p : patches_) out.push_back(p.name);
    return out;
}

bool PolyMesh::isTwoDimensional() const {
    for (const auto& p : patches_)
        if (p.type == PatchType::empty && p.size > 0) return true;
    return false;
}

}  // namespace numels::mesh
