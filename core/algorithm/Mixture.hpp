#pragma once
// Water and air as one effective fluid (REFERENCE.md, DESIGN.md §1): from the
// volume fraction alpha of phase1,
//     rho = alpha rho1 + (1 - alpha) rho2,
//     mu  = alpha rho1 nu1 + (1 - alpha) rho2 nu2      ("viscosity": "mu", the default)
//     mu  = rho (alpha nu1 + (1 - alpha) nu2)          ("viscosity": "nu", the paper's)
// Mixing mu is what interFoam does and keeps the air's viscosity from being
// multiplied by the water's density in interface cells; mixing nu is the
// reference paper's. Properties use alpha clipped to [0, 1], so an overshoot
// of the transport never makes a density negative.
//   "physics": {"model": "twoPhase", "gravity": [0, -9.81, 0],
//               "phase1": {"name": "water", "rho": 998.2, "nu": 1.004e-6},
//               "phase2": {"name": "air", "rho": 1.205, "nu": 1.51e-5}}
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "fields/CellField.hpp"

#include <string>

namespace numels::algorithm {

struct Phase {
    std::string name;
    double rho, nu;
};

class NUMELS_API Mixture {
public:
    /// Reads physics.phase1, physics.phase2 and physics.viscosity (validated here).
    explicit Mixture(const Dict& physics);
    static void declare(ParamSpec& spec);

    const Phase& phase1() const { return phase1_; }
    const Phase& phase2() const { return phase2_; }
    bool mixesNu() const { return mixNu_; }

    double rho(double alpha) const;
    double mu(double alpha) const;

    /// rho and mu in every cell and on every boundary face (the fields must
    /// have calculated boundaries: makeCalculatedBoundary).
    void update(const fields::CellField<double>& alpha, fields::CellField<double>& rho,
                fields::CellField<double>& mu) const;

private:
    Phase phase1_, phase2_;
    bool mixNu_ = false;
};

/// Gives every patch of `field` a calculated (owner-set) condition.
NUMELS_API void makeCalculatedBoundary(fields::CellField<double>& field, const fields::FieldStore& store);

}  // namespace numels::algorithm
