#pragma once
// The non-template side of the registries, one object in libnumels_core:
// which families exist (for `numels list`), and a journal of every
// registration (which library added which name), so the plugin loader can
// report duplicates and libraries that register nothing, and take back what a
// rejected library registered.
#include "Export.hpp"
#include "dictionary/ParamSpec.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace numels::registry {

struct EntryInfo {
    std::string name;
    std::string summary;
    const dictionary::ParamSpec* params = nullptr;
    std::string library;
};

struct Registration {
    std::string family;
    std::string name;
    std::string library;
    std::string duplicateOf;  ///< library that had the name first, "" if none
    std::function<void()> undo;  ///< removes the entry again (none for a duplicate, which was not added)
};

class NUMELS_API Catalogue {
public:
    static Catalogue& instance();

    /// A registry announces its family (with a variant such as "scalar").
    void addFamily(const std::string& family, const std::string& variant, std::function<std::vector<EntryInfo>()> lister,
                   std::string description);
    /// Families, sorted, each with its variants' entries.
    struct Family {
        std::string description;
        std::map<std::string, std::function<std::vector<EntryInfo>()>> variants;
    };
    const std::map<std::string, Family>& families() const { return families_; }

    void record(Registration r) { journal_.push_back(std::move(r)); }
    const std::vector<Registration>& journal() const { return journal_; }
    /// Removes every entry registered after the journal had `size` records,
    /// newest first, and forgets those records (a rejected plugin leaves nothing).
    void rollback(std::size_t size);

    /// The library whose static registrars are running (set by the loader).
    const std::string& currentLibrary() const { return current_; }
    void setCurrentLibrary(std::string name) { current_ = std::move(name); }

private:
    std::map<std::string, Family> families_;
    std::vector<Registration> journal_;
    std::string current_ = "(linked in)";
};

}  // namespace numels::registry
