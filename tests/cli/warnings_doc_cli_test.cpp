// docs/warnings.md against the warnings in the code, both ways: every id of the library's table
// (jetridge/warnings.hpp) has a section with its meaning and what to do, every section is an id
// of the table, every id is given somewhere in the sources, and the CLI prints warnings in one
// place only.
#include <jetridge/warnings.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

const std::string source_dir = JETRIDGE_SOURCE_DIR;

std::set<std::string> documented_ids(const std::string& doc) {
  std::set<std::string> ids;
  const std::regex heading(R"(\n### `([a-z0-9-]+)`\n)");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), heading); it != std::sregex_iterator(); ++it)
    ids.insert((*it)[1]);
  return ids;
}

// Every .cpp/.hpp under src/, apps/ and include/, with its text.
std::vector<std::pair<std::string, std::string>> sources() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const char* top : {"src", "apps", "include"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(source_dir + "/" + top)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp"))
        out.emplace_back(e.path().string().substr(source_dir.size() + 1), testing::read_file(e.path().string()));
    }
  return out;
}

TEST(cli_warnings_doc, EveryWarningDocumentedAndEverySectionAWarning) {
  const std::string doc = testing::read_file(source_dir + "/docs/warnings.md");
  const std::set<std::string> documented = documented_ids(doc);
  std::set<std::string> registered;
  for (const WarningKind& k : warning_kinds) registered.insert(std::string(k.id));
  ASSERT_GE(registered.size(), 10u);
  for (const std::string& id : registered) EXPECT_TRUE(documented.count(id)) << id << " is not in docs/warnings.md";
  for (const std::string& id : documented) EXPECT_TRUE(registered.count(id)) << id << " is documented but never given";
  // Each section says what it means and what to do.
  for (const std::string& id : documented) {
    const std::size_t at = doc.find("### `" + id + "`");
    const std::size_t end = doc.find("\n#", at + 1);
    const std::string section = doc.substr(at, end == std::string::npos ? std::string::npos : end - at);
    EXPECT_NE(section.find("**Means:**"), std::string::npos) << id;
    EXPECT_NE(section.find("**Do:**"), std::string::npos) << id;
  }
}

TEST(cli_warnings_doc, EveryIdIsGivenByTheCode) {
  std::set<std::string> used;
  const std::regex call(R"re(warning\(\s*"([a-z0-9-]+)")re");
  for (const auto& [path, text] : sources())
    for (auto it = std::sregex_iterator(text.begin(), text.end(), call); it != std::sregex_iterator(); ++it)
      used.insert((*it)[1]);
  for (const WarningKind& k : warning_kinds)
    EXPECT_TRUE(used.count(std::string(k.id))) << k.id << " is in the table but no code gives it";
}

TEST(cli_warnings_doc, OnePlacePrintsWarnings) {
  // The CLI's stderr warnings all go through print_warning (apps/summary.cpp); the library's are tagged strings.
  for (const auto& [path, text] : sources()) {
    if (path == "apps/summary.cpp") continue;
    EXPECT_EQ(text.find("warning: %s"), std::string::npos) << path << " prints a warning of its own";
    EXPECT_EQ(text.find(": warning:"), std::string::npos) << path << " prints a warning of its own";
  }
  const std::string summary = testing::read_file(source_dir + "/apps/summary.cpp");
  EXPECT_NE(summary.find("warning [%s]"), std::string::npos);
}

TEST(cli_warnings_doc, WarningsAreTaggedStrings) {
  const std::string w = warning("odd-crossings", "12 triangles");
  EXPECT_EQ(w, "odd-crossings: 12 triangles");
  EXPECT_EQ(warning_id(w), "odd-crossings");
  EXPECT_EQ(warning_id("no-such-id: text"), "");
  EXPECT_EQ(warning_id("plain text"), "");
}

}  // namespace
}  // namespace jetridge
