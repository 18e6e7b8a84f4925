#pragma once
// inletOutlet: fixed value where the flux enters the domain, zero gradient
// where it leaves (by the sign of the face flux, named by "flux").
//   "outlet": {"alpha": {"type": "inletOutlet", "inletValue": 0}}
#include "fields/PatchField.hpp"

#include <string>
#include <vector>

namespace numels::boundary {

template <class T> class InletOutlet : public fields::PatchField<T> {
public:
    InletOutlet(const fields::PatchContext& context, const Dict& dict);
    static ParamSpec parameters();
    void evaluate(std::span<const T> cellValues) override;
    void valueCoeffs(std::span<T> internal, std::span<T> boundary) const override;
    void gradientCoeffs(std::span<T> internal, std::span<T> boundary) const override;

private:
    bool inflow(Index i) const;
    T inletValue_;
    std::string fluxName_;
    const std::vector<double>* flux_;  ///< the run's face flux of that name, over all faces
};

}  // namespace numels::boundary
