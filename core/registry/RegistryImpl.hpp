#pragma once
// Definitions of Registry<Base>; included only by the core file that
// instantiates a family's registry (`template class Registry<Base>;`).
#include "registry/Catalogue.hpp"
#include "registry/Registry.hpp"
#include "dictionary/Suggest.hpp"

#include <set>

namespace numels::registry {

template <class Base> Registry<Base>& Registry<Base>::instance() {
    static Registry table;
    return table;
}

template <class Base> std::string variantOf() {
    if constexpr (requires { Base::familyVariant; })
        return std::string(Base::familyVariant);
    else
        return "";
}

template <class Base> Registry<Base>::Registry() {
    Catalogue::instance().addFamily(
        std::string(Base::family), variantOf<Base>(),
        [this] {
            std::vector<EntryInfo> out;
            for (const auto& [name, e] : entries_) out.push_back({name, e.summary, &e.params, e.library});
            return out;
        },
        std::string(Base::familyDescription));
}

template <class Base> void Registry<Base>::add(std::string name, Entry entry) {
    Registration r{std::string(Base::family), name, entry.library, "", {}};
    const auto it = entries_.find(name);
    if (it != entries_.end()) {
        r.duplicateOf = it->second.library;
    } else {
        r.undo = [this, name] { entries_.erase(name); };
        entries_.emplace(std::move(name), std::move(entry));
    }
    Catalogue::instance().record(std::move(r));
}

template <class Base> bool Registry<Base>::has(const std::string& name) const { return entries_.count(name) > 0; }

template <class Base> std::vector<std::string> Registry<Base>::names() const {
    std::vector<std::string> out;
    for (const auto& [name, e] : entries_) out.push_back(name);
    return out;
}

template <class Base> std::string Registry<Base>::validNamesLine() const {
    std::set<std::string> libraries;
    for (const auto& [name, e] : entries_) libraries.insert(e.library);
    std::string libs;
    for (const auto& l : libraries) libs += (libs.empty() ? "" : ", ") + l;
    std::string what = std::string(Base::family);
    const std::string variant = variantOf<Base>();
    if (!variant.empty()) what += " (" + variant + ")";
    if (entries_.empty()) return "no " + what + " is loaded; load one with \"plugins\"";
    return "valid " + what + " names: " + dictionary::joinNames(names()) + "   [" + libs +
           "]; load more with \"plugins\"";
}

template <class Base> auto Registry<Base>::entry(const std::string& name, const Dict& where) const -> const Entry& {
    const auto it = entries_.find(name);
    if (it == entries_.end()) {
        std::string what = std::string(Base::family);
        const std::string variant = variantOf<Base>();
        if (!variant.empty()) what = variant + " " + what;
        where.fail("unknown " + what + " \"" + name + "\";" + dictionary::didYouMean(name, names()) + "\n  " +
                   validNamesLine());
    }
    return it->second;
}

template <class Base>
std::unique_ptr<Base> Registry<Base>::create(const Context& context, const Dict& dict) const {
    const std::string name = typeOf(dict, Base::family);
    const Dict typeWhere = dict.isString() ? dict : dict.sub("type");
    const Entry& e = entry(name, typeWhere);
    dictionary::ParamSpec spec = e.params;
    spec.optional("type", ParamType::string, "", "the name of this " + std::string(Base::family));
    const Dict settings = dict.isString() ? Dict::fromJson(nlohmann::json::object(), dict.file(), dict.path())
                                          : dict;
    return e.make(context, settings.validated(spec, name));
}

}  // namespace numels::registry
