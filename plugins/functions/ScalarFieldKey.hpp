#pragma once
// The scalar cell field a function object names under a key ("field":
// "alpha"), checked at construction so that a misspelt name fails before the
// run, with the run's fields listed.
#include "dictionary/Dict.hpp"
#include "fields/FieldStore.hpp"

#include <string>

namespace numels::functions {

/// The field name under `key`; an input error at `key` if the run has no such scalar field.
std::string scalarFieldKey(const fields::FieldStore& store, const Dict& dict, const std::string& key);

}  // namespace numels::functions
