#pragma once
// Mass and inertia of a rigid body: the inertia tensor about the centre of
// mass in body axes, symmetric positive definite and satisfying the triangle
// inequalities of its principal moments (I1 <= I2 + I3, ...), which any real
// mass distribution does; anything else is an input error at its key.
//   "mass": 241, "inertia": [[10, 0, 0], [0, 20, 0], [0, 0, 25]]
#include "Export.hpp"
#include "Types.hpp"
#include "dictionary/Dict.hpp"

namespace numels::body {

struct NUMELS_API MassProperties {
    double mass = 1.0;            ///< [kg]
    Mat3 inertia = Mat3::Identity();  ///< about the centre of mass, body axes [kg m2]

    /// Checked values; throws InputError naming `where` (the body's path).
    static MassProperties checked(double mass, const Mat3& inertia, const std::string& where);
    /// From the keys `mass` and `inertia` of a body dictionary.
    static MassProperties read(const Dict& body);
};

}  // namespace numels::body
