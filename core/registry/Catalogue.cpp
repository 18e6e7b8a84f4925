#include "registry/Catalogue.hpp"

namespace numels::registry {

Catalogue& Catalogue::instance() {
    static Catalogue catalogue;
    return catalogue;
}

void Catalogue::addFamily(const std::string& family, const std::string& variant,
                          std::function<std::vector<EntryInfo>()> lister, std::string description) {
    Family& f = families_[family];
    if (f.description.empty()) f.description = std::move(description);
    f.variants[variant] = std::move(lister);
}

void Catalogue::rollback(std::size_t size) {
    while (journal_.size() > size) {
        if (journal_.back().undo) journal_.back().undo();
        journal_.pop_back();
    }
}

}  // namespace numels::registry
