#include "body/MassProperties.hpp"

#include "InputError.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace numels::body {

namespace {
std::string show(const Mat3& m) {
    std::ostringstream s;
    s << "[[" << m(0, 0) << ", " << m(0, 1) << ", " << m(0, 2) << "], [" << m(1, 0) << ", " << m(1, 1) << ", "
      << m(1, 2) << "], [" << m(2, 0) << ", " << m(2, 1) << ", " << m(2, 2) << "]]";
    return s.str();
}
}  // namespace

MassProperties MassProperties::checked(double mass, const Mat3& inertia, const std::string& where) {
    if (!(mass > 0) || !std::isfinite(mass))
        throw InputError(where + ".mass: expected a mass > 0 [kg], found " + std::to_string(mass));
    const double scale = inertia.cwiseAbs().maxCoeff();
    const std::string expected = where + ".inertia: expected a symmetric positive definite 3x3 matrix [kg m2]";
    if (!inertia.allFinite() || !(scale > 0) || (inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
        throw InputError(expected + ", found " + show(inertia) + " (not symmetric)");
    const Vec3 principal = Eigen::SelfAdjointEigenSolver<Mat3>(inertia).eigenvalues();
    if (!(principal.minCoeff() > 0))
        throw InputError(expected + ", found " + show(inertia) + " (principal moments " +
                         std::to_string(principal[0]) + ", " + std::to_string(principal[1]) + ", " +
                         std::to_string(principal[2]) + ")");
    // A mass distribution has I1 <= I2 + I3 for every ordering.
    if (principal[2] > (principal[0] + principal[1]) * (1 + 1e-12))
        throw InputError(where + ".inertia: the principal moments " + std::to_string(principal[0]) + ", " +
                         std::to_string(principal[1]) + ", " + std::to_string(principal[2]) +
                         " break the triangle inequality (the largest exceeds the sum of the others): no body has them");
    return {mass, inertia};
}

MassProperties MassProperties::read(const Dict& body) {
    const Dict rows = body.sub("inertia");
    if (!rows.json().is_array() || rows.json().size() != 3) rows.fail("expected 3 rows of 3 values [kg m2]");
    Mat3 inertia;
    for (int i = 0; i < 3; ++i) inertia.row(i) = rows.at(static_cast<std::size_t>(i)).as<Vec3>().transpose();
    return checked(body.get<double>("mass"), inertia, body.path());
}

}  // namespace numels::body
