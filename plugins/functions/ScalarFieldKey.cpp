#include "ScalarFieldKey.hpp"

#include "dictionary/Suggest.hpp"

namespace numels::functions {

std::string scalarFieldKey(const fields::FieldStore& store, const Dict& dict, const std::string& key) {
    const std::string name = dict.get<std::string>(key);
    if (store.hasScalar(name)) return name;
    const auto known = store.cellFieldNames();
    const std::string what = store.hasVector(name) ? "\"" + name + "\" is a vector field; expected a scalar field"
                                                   : "this run has no field \"" + name + "\";" +
                                                         dictionary::didYouMean(name, known);
    dict.fail(what + "\n  fields of this run: " + dictionary::joinNames(known), key);
}

}  // namespace numels::functions
