// Every file the pages and the reports name resolves inside the repository: a relative
// Markdown link of any *.md of the tree, and any "*.md" path named in README.md, docs/,
// data/ (READMEs, flagfiles, rows files) or in a string of io/ and apps/ (the texts of
// report.md and table.md). report.md, table.md and plan.md are outputs, not files of the
// tree. Design-card files outside the repository (DATASET.md ...) are what this catches.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/apps/app_test_util.h"

namespace boresight::testing {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = BORESIGHT_SOURCE_DIR;

// Files of the tree under `folder` (build and output directories left out).
std::vector<fs::path> FilesUnder(const fs::path& folder) {
  std::vector<fs::path> files;
  if (!fs::exists(folder)) return files;
  for (auto it = fs::recursive_directory_iterator(folder); it != fs::end(it); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() &&
        (name[0] == '.' || name.rfind("build", 0) == 0 || name == "out"))
      it.disable_recursion_pending();
    else if (it->is_regular_file())
      files.push_back(it->path());
  }
  return files;
}

bool Resolves(const fs::path& from_folder, const std::string& target) {
  return fs::exists(from_folder / target) || fs::exists(kSource / target);
}

bool IsOutputName(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  return name == "report.md" || name == "table.md" || name == "plan.md";
}

TEST(DocLinksTest, EveryMarkdownLinkNamesAFileOfTheTree) {
  static const std::regex kLink(R"(\]\(([^)\s]+)\))");
  int links = 0;
  for (const fs::path& page : FilesUnder(kSource)) {
    if (page.extension() != ".md") continue;
    const std::string text = ReadFile(page.string());
    for (auto m = std::sregex_iterator(text.begin(), text.end(), kLink);
         m != std::sregex_iterator(); ++m) {
      std::string target = (*m)[1].str();
      if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0 ||
          target[0] == '#')
        continue;
      target = target.substr(0, target.find('#'));
      ++links;
      EXPECT_TRUE(fs::exists(page.parent_path() / target))
          << fs::relative(page, kSource).string() << ": link to " << target
          << ", not a file of the repository";
    }
  }
  EXPECT_GT(links, 5);
}

TEST(DocLinksTest, EveryPageNamedInTheDocsDataAndReportsExists) {
  static const std::regex kMd(R"([A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md\b)");
  static const std::regex kString(R"("(?:[^"\\]|\\.)*")");
  std::vector<fs::path> files = {kSource / "README.md"};
  for (const char* folder : {"docs", "data"})
    for (const fs::path& f : FilesUnder(kSource / folder))
      if (f.extension() == ".md" || f.extension() == ".flags" || f.extension() == ".rows")
        files.push_back(f);
  std::vector<fs::path> sources;
  for (const char* folder : {"io", "apps"})
    for (const fs::path& f : FilesUnder(kSource / folder))
      if (f.extension() == ".cc") sources.push_back(f);
  auto check = [](const fs::path& file, const std::string& text) {
    for (auto m = std::sregex_iterator(text.begin(), text.end(), kMd);
         m != std::sregex_iterator(); ++m) {
      const std::string named = m->str();
      if (IsOutputName(named)) continue;
      EXPECT_TRUE(Resolves(file.parent_path(), named))
          << fs::relative(file, kSource).string() << " names " << named
          << ", not a file of the repository";
    }
  };
  for (const fs::path& f : files) check(f, ReadFile(f.string()));
  // In sources only the strings: what a report prints (comments may cite the design
  // card).
  for (const fs::path& f : sources) {
    const std::string text = ReadFile(f.string());
    for (auto s = std::sregex_iterator(text.begin(), text.end(), kString);
         s != std::sregex_iterator(); ++s)
      check(f, s->str());
  }
}

}  // namespace
}  // namespace boresight::testing
