#pragma once
// relaxation: a forcing zone that relaxes the velocity and alpha towards a
// target, the absorbing (or generating) zone of a numerical wave tank. The
// target is still water (velocity zero, alpha the fraction of the cell below
// the still-water level) or the case's wave (alpha the fraction below its
// surface, tangent plane through the cell, and the wave's velocity at the
// cell, times that fraction), both at the cell's inertial position: a zone
// at the outlet of a domain that moves with a ship targets the sea the ship
// is in. The rate is r = w(xi) rate, with the weight w of ZoneExtent.hpp
// (exponential blending, n = 3.5, by default).
//   "zones": {"outlet": {"type": "relaxation", "from": [12, 0, 0], "to": [16, 0, 0], "target": "stillWater", "rate": 10}}
#include "fields/CellTetrahedra.hpp"
#include "waves/Zone.hpp"
#include "waves/ZoneExtent.hpp"

#include <vector>

namespace numels::waves {

class Wave;

class Relaxation : public Zone {
public:
    Relaxation(const ZoneContext& context, const Dict& dict);
    static ParamSpec parameters();
    void addVelocityRelaxation(double t, std::span<const Vec3> U, std::span<double> rate,
                               std::span<Vec3> rateTarget) const override;
    void addAlphaRelaxation(double t, std::span<double> rate, std::span<double> rateTarget) const override;

private:
    /// The target fraction and velocity (inertial) of zone cell i at t.
    double targetFraction(std::size_t i, double t, Vec3& velocity) const;

    const mesh::PolyMesh& mesh_;
    const fields::FieldStore& store_;
    ZoneExtent extent_;
    const Wave* wave_ = nullptr;  ///< null: still water
    double rate_;
    std::vector<std::vector<fields::Tetrahedron>> tets_;  ///< of each zone cell, mesh coordinates
};

}  // namespace numels::waves
