// Aitken relaxation of coupling iterations on the added-mass model of a
// light body: the body's acceleration a under a load F and the fluid's
// reaction -m_a a to the last guess, a_{k+1} = (F - m_a a_k) / m. Without
// relaxation the iteration diverges once m_a > m; with Aitken it converges
// in a few iterations, also when the DoF differ.
#include "body/AitkenRelaxation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace numels::body {
namespace {

struct Body {
    std::vector<double> mass, addedMass, load;
    std::vector<double> map(const std::vector<double>& a) const {
        std::vector<double> out(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) out[i] = (load[i] - addedMass[i] * a[i]) / mass[i];
        return out;
    }
    double error(const std::vector<double>& a) const {
        double e = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - load[i] / (mass[i] + addedMass[i])));
        return e;
    }
};

// Iterations to reach 1e-12, or -1 after 200.
int iterations(const Body& b, AitkenRelaxation* relax) {
    std::vector<double> a(b.mass.size(), 0.0);
    if (relax) relax->beginStep();
    for (int k = 1; k <= 200; ++k) {
        const auto mapped = b.map(a);
        if (relax)
            relax->next(a, mapped);
        else
            a = mapped;
        if (!std::isfinite(a[0])) return -1;
        if (b.error(a) < 1e-12) return k;
    }
    return -1;
}

TEST(AitkenRelaxation, LightBodyConvergesWherePlainIterationDiverges) {
    const Body light{{0.2}, {1.0}, {3.0}};  // density 0.2 of water's, added mass of the displaced water
    EXPECT_EQ(iterations(light, nullptr), -1);
    AitkenRelaxation aitken(0.5);
    const int k = iterations(light, &aitken);
    EXPECT_GT(k, 0);
    EXPECT_LE(k, 4);  // a scalar linear map: the secant gets the exact factor at the second iteration
}

TEST(AitkenRelaxation, SeveralDofWithDifferentAddedMassesConverge) {
    const Body box{{0.2, 0.2, 0.05}, {1.0, 0.3, 0.4}, {3.0, -1.0, 0.2}};  // heave, surge, pitch
    AitkenRelaxation aitken(0.5);
    const int k = iterations(box, &aitken);
    EXPECT_GT(k, 0);
    EXPECT_LE(k, 40);
    // The next step starts from the factor this one ended with and converges too.
    const int again = iterations(box, &aitken);
    EXPECT_GT(again, 0);
    EXPECT_LE(again, 40);
}

}  // namespace
}  // namespace numels::body
