#include "mesh/HullForm.hpp"

#include "registry/RegistryImpl.hpp"

template class numels::registry::Registry<numels::mesh::HullForm>;

namespace {
// Created at load time so that `numels list` shows the family even when empty.
[[maybe_unused]] const auto& announced = numels::registry::Registry<numels::mesh::HullForm>::instance();
}
