#include "registry/PluginLoader.hpp"

#include "InputError.hpp"
#include "fields/PatchField.hpp"
#include "mesh/MeshSource.hpp"
#include "registry/Catalogue.hpp"
#include "registry/PluginManifest.hpp"

#include "DictTestSupport.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace numels {
namespace {

using testing::HasSubstr;
namespace fs = std::filesystem;

const fs::path pluginDir = NUMELS_PLUGIN_DIR;
const fs::path testPluginDir = NUMELS_TEST_PLUGIN_DIR;

using test::errorOf;

fs::path tempDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("numels-loader-" + name + "-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

TEST(PluginLoader, LoadsABuiltInPluginAndItsNames) {
    registry::PluginLoader loader;
    loader.load(pluginDir / "libnumels_boundary.so");
    EXPECT_TRUE(registry::Registry<fields::PatchField<double>>::instance().has("fixedValue"));
    EXPECT_TRUE(registry::Registry<fields::PatchField<Vec3>>::instance().has("noSlip"));
    loader.load(pluginDir / "libnumels_boundary.so");  // a second load of the same file is a no-op
    EXPECT_EQ(loader.loaded().size(), 1u);
}

TEST(PluginLoader, DuplicateNamesFromTwoLibrariesAreAnError) {
    registry::PluginLoader loader;
    loader.load(pluginDir / "libnumels_boundary.so");
    const fs::path copy = tempDir("dup") / "libnumels_boundaryCopy.so";
    fs::copy_file(pluginDir / "libnumels_boundary.so", copy, fs::copy_options::overwrite_existing);
    const std::string msg = errorOf([&] { loader.load(copy); });
    EXPECT_THAT(msg, HasSubstr("is registered twice: by libnumels_boundary.so and by libnumels_boundaryCopy.so"));
    fs::remove_all(copy.parent_path());
}

TEST(PluginLoader, MissingFileIsAnError) {
    registry::PluginLoader loader;
    EXPECT_THAT(errorOf([&] { loader.load("libnumels_nothing.so", "/tmp"); }), HasSubstr("no such file"));
}

TEST(PluginLoader, LibraryThatIsNotAPluginIsAnError) {
    registry::PluginLoader loader;
    const fs::path core = pluginDir.parent_path().parent_path() / "libnumels_core.so";
    EXPECT_THAT(errorOf([&] { loader.load(core); }), HasSubstr("not a numels plugin"));
}

TEST(PluginLoader, FileThatIsNotALibraryQuotesDlerror) {
    const fs::path bogus = tempDir("bogus") / "libnumels_bogus.so";
    { std::ofstream(bogus) << "not an ELF file"; }
    registry::PluginLoader loader;
    EXPECT_THAT(errorOf([&] { loader.load(bogus); }), HasSubstr("cannot load"));
    fs::remove_all(bogus.parent_path());
}

using MeshSources = registry::Registry<mesh::MeshSource>;

bool journalMentions(const std::string& library) {
    for (const auto& r : registry::Catalogue::instance().journal())
        if (r.library == library) return true;
    return false;
}

TEST(PluginLoader, AbiMismatchIsRejectedAndLeavesNoEntry) {
    registry::PluginLoader loader;
    const fs::path lib = testPluginDir / "libnumels_testAbiMismatch.so";
    const std::string msg = errorOf([&] { loader.load(lib); });
    EXPECT_THAT(msg, HasSubstr("built for plugin ABI " + std::to_string(pluginAbiVersion + 1)));
    EXPECT_FALSE(MeshSources::instance().has("testAbiMismatch"));
    EXPECT_FALSE(journalMentions("libnumels_testAbiMismatch.so"));
    EXPECT_TRUE(loader.loaded().empty());
    // A second attempt gives the same error, not "registers nothing".
    EXPECT_EQ(errorOf([&] { loader.load(lib); }), msg);
}

TEST(PluginLoader, DuplicateNameRejectsTheWholeLibrary) {
    registry::PluginLoader loader;
    loader.load(pluginDir / "libnumels_mesh.so");
    const std::string msg = errorOf([&] { loader.load(testPluginDir / "libnumels_testDuplicate.so"); });
    EXPECT_THAT(msg, HasSubstr("meshSource \"block\" is registered twice: by libnumels_mesh.so and by "
                               "libnumels_testDuplicate.so"));
    EXPECT_FALSE(MeshSources::instance().has("testOnlyHere"));
    const Dict where = Dict::parse("{}", "case.json");
    EXPECT_EQ(MeshSources::instance().entry("block", where).library, "libnumels_mesh.so");
    EXPECT_FALSE(journalMentions("libnumels_testDuplicate.so"));
    EXPECT_EQ(loader.loaded().size(), 1u);
}

TEST(PluginLoader, LibraryThatRegistersNothingIsAnError) {
    registry::PluginLoader loader;
    EXPECT_THAT(errorOf([&] { loader.load(testPluginDir / "libnumels_testNothing.so"); }),
                HasSubstr("libnumels_testNothing.so: registers nothing"));
    EXPECT_TRUE(loader.loaded().empty());
}

TEST(PluginLoader, SearchPathEntryThatIsMissingOrAFileSaysSo) {
    registry::PluginLoader loader;
    EXPECT_THAT(errorOf([&] { loader.loadSearchPath("/nonexistent/numels/plugins"); }),
                HasSubstr("NUMELS_PLUGIN_PATH: /nonexistent/numels/plugins does not exist"));
    const std::string file = (pluginDir / "libnumels_boundary.so").string();
    const std::string msg = errorOf([&] { loader.loadSearchPath((pluginDir.string() + ":" + file).c_str()); });
    EXPECT_THAT(msg, HasSubstr("NUMELS_PLUGIN_PATH: " + file + " is a file, not a folder"));
    EXPECT_THAT(msg, testing::Not(HasSubstr("installed completely")));
}

}  // namespace
}  // namespace numels
