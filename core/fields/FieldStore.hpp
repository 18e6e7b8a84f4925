#pragma once
// Typed look-up of the fields a run holds, for boundary conditions and
// function objects that need another field (inletOutlet needs the flux).
// A miss lists what is there. No global state: the algorithm owns the store.
#include "Export.hpp"
#include "Types.hpp"

#include <map>
#include <string>
#include <vector>

namespace numels::linear {
struct SolveStats;
}

namespace numels::motion {
struct MeshPlacement;
}

namespace numels::waves {
class Wave;
}

namespace numels::fields {

template <class T> class CellField;

/// Gravity of a run with a free surface, for the conditions and functions
/// that need heights: g [m/s2] and the still-water level h_ref [m] measured
/// against g, so that the hydrostatic head g.x - g.x_ref is gh(x) (zero on
/// the still-water level, interFoam's gh with hRef).
struct Gravity {
    Vec3 g = Vec3::Zero();
    double referenceLevel = 0;
    double gh(const Vec3& x) const { return g.dot(x) + g.norm() * referenceLevel; }
    /// The unit vector against gravity ("up").
    Vec3 up() const { return -g.normalized(); }
};

class NUMELS_API FieldStore {
public:
    void addScalar(const std::string& name, const CellField<double>* f) { scalars_[name] = f; }
    void addVector(const std::string& name, const CellField<Vec3>* f) { vectors_[name] = f; }
    /// Face fields are plain arrays over all faces (internal, then boundary).
    void addFaceScalar(const std::string& name, const std::vector<double>* f) { faceScalars_[name] = f; }

    /// The statistics of the latest linear solve of an equation ("U", "p").
    void addSolveStats(const std::string& equation, const linear::SolveStats* stats) { solves_[equation] = stats; }
    const linear::SolveStats& solveStats(const std::string& equation) const;
    /// Names of the equations with solve statistics, sorted.
    std::vector<std::string> equationNames() const;

    const CellField<double>& scalar(const std::string& name) const;
    const CellField<Vec3>& vector(const std::string& name) const;
    const std::vector<double>& faceScalar(const std::string& name) const;
    bool hasFaceScalar(const std::string& name) const { return faceScalars_.count(name) > 0; }
    bool hasScalar(const std::string& name) const { return scalars_.count(name) > 0; }
    bool hasVector(const std::string& name) const { return vectors_.count(name) > 0; }

    /// Set by a mode with gravity (twoPhase); `who` names the asker in the
    /// error when there is none ("interfaceHeight").
    void setGravity(const Gravity& gravity) { gravity_ = gravity; hasGravity_ = true; }
    bool hasGravity() const { return hasGravity_; }
    const Gravity& gravity(const std::string& who) const;
    /// Names of the cell fields, scalar and vector, sorted.
    std::vector<std::string> cellFieldNames() const;

    /// The case's incoming wave (case.json "wave"), set by a mode with
    /// gravity; `who` names the asker in the error when there is none.
    void setWave(const waves::Wave* wave) { wave_ = wave; }
    bool hasWave() const { return wave_ != nullptr; }
    const waves::Wave& wave(const std::string& who) const;

    /// The placement of a mesh that moves (motion/MeshPlacement.hpp), kept
    /// current by the mode: walls move with the grid, inertial vectors turn
    /// into mesh components. Without one the mesh is at rest.
    void setPlacement(const motion::MeshPlacement* placement) { placement_ = placement; }
    const motion::MeshPlacement& placement() const;

private:
    std::map<std::string, const CellField<double>*> scalars_;
    std::map<std::string, const CellField<Vec3>*> vectors_;
    std::map<std::string, const std::vector<double>*> faceScalars_;
    std::map<std::string, const linear::SolveStats*> solves_;
    Gravity gravity_;
    bool hasGravity_ = false;
    const motion::MeshPlacement* placement_ = nullptr;
    const waves::Wave* wave_ = nullptr;
};

}  // namespace numels::fields
