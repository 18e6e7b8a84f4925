#pragma once
// p_rgh from a pressure p on an open boundary of a two-phase run
// (p_rgh = p - rho gh, gh from the run's gravity at the face centre and rho
// the face's mixture density), a fixed value for the pressure equation:
//   prghPressure       a static pressure p: a still-water outlet, a tank's
//                      side below the surface held hydrostatic
//   prghTotalPressure  a total pressure p0: an atmosphere that air may flow
//                      in through, p = p0 - 1/2 rho |U|^2 where the flux
//                      enters, p0 where it leaves (interFoam's)
// Faces are evaluated where the mesh puts them now, never at a rest position.
//   "atmosphere": {"p_rgh": {"type": "prghTotalPressure", "p0": 0},
//                  "U": "pressureInletOutletVelocity", "alpha": {"type": "inletOutlet", "inletValue": 0}}
#include "fields/PatchField.hpp"

#include <vector>

namespace numels::fields {
template <class T> class CellField;
struct Gravity;
}  // namespace numels::fields

namespace numels::boundary {

class PrghPressure : public fields::PatchField<double> {
public:
    enum class Kind { staticPressure, totalPressure };
    PrghPressure(const fields::PatchContext& context, const Dict& dict, Kind kind);
    void update(double time) override;
    void evaluate(std::span<const double> cellValues) override;
    void valueCoeffs(std::span<double> internal, std::span<double> boundary) const override;
    void gradientCoeffs(std::span<double> internal, std::span<double> boundary) const override;
    bool fixesValue() const override { return true; }

private:
    Kind kind_;
    double pressure_;  ///< p or p0 [Pa]
    const fields::Gravity& gravity_;
    const fields::CellField<double>& rho_;
    const fields::CellField<Vec3>* U_ = nullptr;
    const std::vector<double>* flux_ = nullptr;
};

class PrghStaticPressure : public PrghPressure {
public:
    PrghStaticPressure(const fields::PatchContext& context, const Dict& dict)
        : PrghPressure(context, dict, Kind::staticPressure) {}
    static ParamSpec parameters();
};

class PrghTotalPressure : public PrghPressure {
public:
    PrghTotalPressure(const fields::PatchContext& context, const Dict& dict)
        : PrghPressure(context, dict, Kind::totalPressure) {}
    static ParamSpec parameters();
};

}  // namespace numels::boundary
