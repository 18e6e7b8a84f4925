#pragma once
// Builds a field's boundary conditions from the case's "boundary" section:
// boundary.<patch>.<field> for every patch, except that patches of mesh type
// `empty` and `symmetry` set the condition of all fields themselves. A key
// may also be a regular expression over patch names, as in OpenFOAM:
//   "boundary": {"(left|right)Wall": {"U": "noSlip"}, "lid": {...}}
// An exact patch name wins over patterns; a patch that two patterns give the
// same field to is an error (the rule does not depend on the keys' order).
#include "Export.hpp"
#include "dictionary/Dict.hpp"
#include "fields/CellField.hpp"
#include "fields/FieldStore.hpp"

#include <optional>
#include <string>
#include <vector>

namespace numels::fields {

/// Check the section's keys: every key a patch, every patch's keys a field
/// the run has ("did you mean" on both).
NUMELS_API void checkBoundarySection(const Dict& boundary, const mesh::PolyMesh& mesh,
                                     const std::vector<std::string>& fieldNames);

/// The condition of `field` on `patch`: its own key's, else the one pattern
/// key's that matches it; none if neither gives the field.
NUMELS_API std::optional<Dict> conditionFor(const Dict& boundary, const std::string& patch, const std::string& field);

template <class T> void buildBoundary(CellField<T>& field, const Dict& boundary, const FieldStore& store);

}  // namespace numels::fields
