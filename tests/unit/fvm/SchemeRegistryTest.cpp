#include "RowMesh.hpp"

#include "convection/Gamma.hpp"
#include "convection/VanLeer.hpp"
#include "fvm/Nvd.hpp"
#include "registry/Registry.hpp"

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

namespace numels {
namespace {

// A monotone profile on a uniform row, u = 1: the donor of face f is cell f,
// and its normalised value phiTilde_C = 0.0625, 0.17, 0.33, ..., 0.625 on
// faces 1 to 8 (below, between and above Gamma's betaM = 0.1 and 0.25), so
// that the schemes' weights differ from one another and with their parameters.
struct Profile {
    mesh::PolyMesh mesh = testing::makeRow(testing::uniformPoints(12, 1.0));
    std::vector<double> phi{0, 0.001, 0.016, 0.091, 0.241, 0.441, 0.641, 0.791, 0.891, 0.951, 0.981, 0.991};
    std::vector<double> flux = testing::uniformFlux(mesh, 1.0);
    std::vector<Vec3> grad = testing::gaussGradient(mesh, phi, 0.0);
    std::vector<double> weights(const fvm::FaceInterpolation& scheme, double deltaT = 1e-3) const {
        std::vector<double> beta(mesh.nInternalFaces(), -1.0);
        scheme.weights({mesh, phi, grad, flux, deltaT}, beta);
        return beta;
    }
    /// Interior faces (donor and acceptor away from the ends, where the gradient is one-sided).
    std::vector<Index> interiorFaces() const {
        std::vector<Index> faces;
        for (Index f = 1; f + 2 < mesh.nInternalFaces(); ++f) faces.push_back(f);
        return faces;
    }
    double tilde(Index f) const { return fvm::nvd::phiTildeDonor(phi[f], phi[f + 1], grad[f], mesh.geometry().d[f]); }
    double ratio(Index f) const { return fvm::nvd::gradientRatio(phi[f], phi[f + 1], grad[f].dot(mesh.geometry().d[f])); }
};

TEST(SchemeRegistry, CreatesEveryConvectionSchemeByNameWithItsOwnWeights) {
    const Profile p;
    // Each name's defining rule; linear is 1 - w_C = 0.5 on the uniform row.
    const std::vector<std::pair<std::string, std::function<double(Index)>>> rules{
        {"upwind", [](Index) { return 0.0; }},
        {"linear", [](Index) { return 0.5; }},
        {"Gamma", [&](Index f) { return 0.5 * convection::Gamma::blending(p.tilde(f), 0.1); }},
        {"vanLeer", [&](Index f) { return std::min(0.5 * convection::VanLeer::limiter(p.ratio(f)), 1.0); }}};
    std::vector<std::vector<double>> all;
    for (const auto& [name, rule] : rules) {
        SCOPED_TRACE(name);
        EXPECT_TRUE(registry::Registry<fvm::ConvectionScheme>::instance().has(name));
        const auto byName = p.weights(*testing::convectionScheme(p.mesh, name));
        EXPECT_EQ(p.weights(*testing::convectionScheme(p.mesh, {{"type", name}})), byName);
        for (Index f : p.interiorFaces()) EXPECT_NEAR(byName[f], rule(f), 1e-14) << "face " << f;
        all.push_back(byName);
    }
    for (std::size_t i = 0; i < all.size(); ++i)
        for (std::size_t j = i + 1; j < all.size(); ++j) EXPECT_NE(all[i], all[j]) << rules[i].first << " " << rules[j].first;
    // betaM reaches the scheme: where 0.1 < phiTilde_C < 0.25 the default is linear, 0.25 blends.
    const auto gamma025 = p.weights(*testing::convectionScheme(p.mesh, {{"type", "Gamma"}, {"betaM", 0.25}}));
    int blended = 0;
    for (Index f : p.interiorFaces()) {
        EXPECT_NEAR(gamma025[f], 0.5 * convection::Gamma::blending(p.tilde(f), 0.25), 1e-14) << "face " << f;
        if (gamma025[f] != all[2][f]) ++blended;
    }
    EXPECT_GT(blended, 0);
}

TEST(SchemeRegistry, CreatesEveryVofSchemeByNameWithItsParameters) {
    const Profile p;
    const double coSmall = 0.05, coMiddle = 0.5;  // face Courant numbers (dx = 1/12, u = 1)
    const double dtSmall = coSmall / 12, dtMiddle = coMiddle / 12;
    // Below every Courant limit and with the interface normal along the row
    // (cos theta = 1) both reduce to their NVD bound: Hyper-C for CICSAM
    // (Ubbink 1997), min(2 phiTilde_C, 1) for HRIC (Muzaferija & Peric 1998).
    const std::vector<std::pair<std::string, std::function<double(double)>>> bounds{
        {"CICSAM", [&](double t) { return std::min(1.0, t / coSmall); }},
        {"HRIC", [](double t) { return std::min(2.0 * t, 1.0); }}};
    for (const auto& [name, faceTilde] : bounds) {
        SCOPED_TRACE(name);
        EXPECT_TRUE(registry::Registry<fvm::VofScheme>::instance().has(name));
        const auto byName = p.weights(*testing::vofScheme(p.mesh, name), dtSmall);
        EXPECT_EQ(p.weights(*testing::vofScheme(p.mesh, {{"type", name}}), dtSmall), byName);
        for (Index f : p.interiorFaces()) {
            const double t = p.tilde(f);
            ASSERT_GT(t, 0.0);
            ASSERT_LT(t, 1.0);
            EXPECT_NEAR(byName[f], (faceTilde(t) - t) / (1.0 - t), 1e-12) << "face " << f;
        }
    }
    // kGamma reaches CICSAM: 0 is pure ULTIMATE-QUICKEST, less compressive than Ubbink's 1.
    const auto cicsam = p.weights(*testing::vofScheme(p.mesh, "CICSAM"), dtMiddle);
    const auto quickest = p.weights(*testing::vofScheme(p.mesh, {{"type", "CICSAM"}, {"kGamma", 0.0}}), dtMiddle);
    // The Courant limits reach HRIC: at Co = 0.5, (0.2, 0.9) keeps 4/7 of HRIC, the default (0.3, 0.7) 1/2.
    const auto hric = p.weights(*testing::vofScheme(p.mesh, "HRIC"), dtMiddle);
    const auto wider = p.weights(
        *testing::vofScheme(p.mesh, {{"type", "HRIC"}, {"lowerCourant", 0.2}, {"upperCourant", 0.9}}), dtMiddle);
    int lessCompressive = 0, moreCompressive = 0;
    for (Index f : p.interiorFaces()) {
        SCOPED_TRACE(f);
        EXPECT_LE(quickest[f], cicsam[f]);
        EXPECT_GE(wider[f], hric[f]);
        lessCompressive += quickest[f] < cicsam[f];
        moreCompressive += wider[f] > hric[f];
    }
    EXPECT_GT(lessCompressive, 0);
    EXPECT_GT(moreCompressive, 0);
}

TEST(SchemeRegistry, MisspeltParameterIsAnInputError) {
    const mesh::PolyMesh mesh = testing::makeRow(testing::uniformPoints(3, 1.0));
    const std::vector<std::pair<std::string, std::string>> convection{
        {"upwind", "betaM"}, {"linear", "kGamma"}, {"Gamma", "betam"}, {"vanLeer", "limiter"}};
    for (const auto& [name, key] : convection) {
        SCOPED_TRACE(name);
        EXPECT_THROW(testing::convectionScheme(mesh, {{"type", name}, {key, 0.2}}), InputError);
    }
    const std::vector<std::pair<std::string, std::string>> vof{{"CICSAM", "kgamma"}, {"HRIC", "lowerCourrant"}};
    for (const auto& [name, key] : vof) {
        SCOPED_TRACE(name);
        EXPECT_THROW(testing::vofScheme(mesh, {{"type", name}, {key, 0.2}}), InputError);
    }
}

TEST(SchemeRegistry, WrongCaseNameIsAnInputError) {
    const mesh::PolyMesh mesh = testing::makeRow(testing::uniformPoints(3, 1.0));
    EXPECT_THROW(testing::vofScheme(mesh, "cicsam"), InputError);
    EXPECT_THROW(testing::convectionScheme(mesh, "gamma"), InputError);
}

}  // namespace
}  // namespace numels
