#pragma once
// noSlip (velocity): the fluid sticks to the wall, U = the wall's velocity on
// the face: zero on a mesh at rest, the grid's velocity at the face on a
// body-attached mesh that moves (the wall moves with it).
//   "walls": {"U": "noSlip"}
#include "FixedValue.hpp"

namespace numels::boundary {

class NoSlip : public FixedValue<Vec3> {
public:
    NoSlip(const fields::PatchContext& context, const Dict&) : FixedValue<Vec3>(context, Vec3::Zero()) {}
    static ParamSpec parameters() { return {}; }
    void evaluate(std::span<const Vec3> cellValues) override;
};

}  // namespace numels::boundary
