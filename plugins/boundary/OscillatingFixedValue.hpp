#pragma once
// oscillatingFixedValue: a fixed value that varies in time as
//   value(t) = mean + amplitude sin(2 pi t / period + phase),
// on every face of the patch (an oscillating lid or wall, a pulsating inlet).
// The value follows the time the solver asks for (update), so a
// Crank-Nicolson step sees the old value in its old half and the new one in
// its new half.
//   "lid": {"U": {"type": "oscillatingFixedValue", "mean": [0, 0, 0], "amplitude": [1, 0, 0], "period": 1}}
#include "FixedValue.hpp"

namespace numels::boundary {

template <class T> class OscillatingFixedValue : public FixedValue<T> {
public:
    OscillatingFixedValue(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters();
    void update(double time) override;

private:
    T mean_, amplitude_;
    double period_, phase_;
};

}  // namespace numels::boundary
