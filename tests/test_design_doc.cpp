// The design document is in the repository, every citation of it in the tree
// (docs/DESIGN.md, "Section") names a section that exists, and every file and test it cites
// exists.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

// Comment markers at line starts removed and lines joined, so a citation broken across
// comment lines reads as one.
std::string joined(const std::string& text) {
  static const std::regex marker(R"(\n[ \t]*(//|/?\*+/?|#)?[ \t]*)");
  return std::regex_replace(text, marker, " ");
}

std::set<std::string> headings(const std::string& doc) {
  std::set<std::string> out;
  static const std::regex heading(R"((^|\n)#{1,4} ([^\n]+))");
  for (std::sregex_iterator it(doc.begin(), doc.end(), heading), end; it != end; ++it) out.insert((*it)[2]);
  return out;
}

TEST(DesignDoc, EveryCitationInTheTreeNamesASection) {
  const fs::path root(HS_SOURCE_DIR);
  const std::string doc = slurp(root / "docs/DESIGN.md");
  ASSERT_FALSE(doc.empty()) << "docs/DESIGN.md is missing";
  const std::set<std::string> sections = headings(doc);
  ASSERT_GE(sections.size(), 8u);
  static const std::regex citation(R"re(docs/DESIGN\.md,\s+"([^"]+)"(\s+and\s+"([^"]+)")?)re");
  int citations = 0;
  for (const char* folder : {"kernels", "mesh", "host", "bench", "tests", "cmake", "scripts"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      if (!entry.is_regular_file()) continue;
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cpp" && ext != ".cl" && ext != ".sh" && ext != ".txt") continue;
      const std::string text = joined(slurp(entry.path()));
      for (std::sregex_iterator it(text.begin(), text.end(), citation), end; it != end; ++it)
        for (int g : {1, 3}) {
          if (!(*it)[g].matched || (*it)[g].str() == "Section") continue;  // this file's own example
          ++citations;
          EXPECT_TRUE(sections.count((*it)[g].str()))
              << entry.path() << " cites docs/DESIGN.md, \"" << (*it)[g].str() << "\", which has no such section";
        }
    }
  }
  EXPECT_GE(citations, 10);
}

TEST(DesignDoc, NothingCitesADesignDocumentOutsideTheRepository) {
  const fs::path root(HS_SOURCE_DIR);
  // A bare "DESIGN.md" that is not "docs/DESIGN.md" points outside the tree.
  static const std::regex bare(R"((^|[^/A-Za-z])DESIGN\.md)");
  for (const char* folder : {"kernels", "mesh", "host", "bench", "tests", "cmake", "scripts"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      if (!entry.is_regular_file() || entry.path().filename() == "test_design_doc.cpp") continue;
      const std::string text = slurp(entry.path());
      EXPECT_FALSE(std::regex_search(text, bare)) << entry.path() << " cites a DESIGN.md that is not docs/DESIGN.md";
    }
  }
  const std::string readme = slurp(root / "README.md");
  EXPECT_FALSE(std::regex_search(readme, bare)) << "README.md cites a DESIGN.md that is not docs/DESIGN.md";
}

// Every file the design or the performance notebook cites (`path.ext` in backquotes) exists: from the repository's root, or
// from the folder of a module whose files it names by their own path (host/, mesh/, kernels/,
// host/engine/). A name with NAME in it stands for a family of generated files.
TEST(DesignDoc, EveryFileItCitesExists) {
  const fs::path root(HS_SOURCE_DIR);
  const std::string doc = slurp(root / "docs/DESIGN.md") + slurp(root / "docs/PERFORMANCE.md");
  static const std::regex cited(R"re(`([A-Za-z0-9_./-]+\.(h|cpp|cl|md|sh|toml|cmake|txt))`)re");
  int files = 0;
  for (std::sregex_iterator it(doc.begin(), doc.end(), cited), end; it != end; ++it) {
    const std::string path = (*it)[1];
    if (path.find("NAME") != std::string::npos) continue;
    ++files;
    bool found = false;
    for (const char* base : {"", "host/", "mesh/", "kernels/", "tests/", "host/engine/"})
      found = found || fs::exists(root / (std::string(base) + path));
    EXPECT_TRUE(found) << "docs/DESIGN.md or docs/PERFORMANCE.md cites `" << path << "`, which is not in the tree";
  }
  EXPECT_GE(files, 20);
}

// Every test the design cites (`Suite.Name`) is a test of the suite.
TEST(DesignDoc, EveryTestItCitesExists) {
  const fs::path root(HS_SOURCE_DIR);
  const std::string doc = slurp(root / "docs/DESIGN.md");
  std::string tests;
  for (const auto& entry : fs::directory_iterator(root / "tests"))
    if (entry.is_regular_file()) tests += slurp(entry.path());
  static const std::regex cited(R"re(`([A-Z][A-Za-z0-9]+)\.([A-Z][A-Za-z0-9]+)`)re");
  int names = 0;
  for (std::sregex_iterator it(doc.begin(), doc.end(), cited), end; it != end; ++it) {
    const std::string suite = (*it)[1], name = (*it)[2];
    ++names;
    const std::regex defined("TEST(_P|_F)?\\(\\s*" + suite + "\\s*,\\s*" + name + "\\s*\\)");
    EXPECT_TRUE(std::regex_search(tests, defined) || tests.find(suite + "." + name) != std::string::npos)
        << "docs/DESIGN.md cites the test " << suite << "." << name << ", which the suite does not have";
  }
  EXPECT_GE(names, 5);
}

// The design says what is; the measurements and what was tried live in docs/PERFORMANCE.md,
// dated. A design paragraph that reads like a notebook entry (ms figures measured in rounds, or
// "tried and left out") is in the wrong document.
TEST(DesignDoc, MeasurementsLiveInThePerformanceNotebook) {
  const fs::path root(HS_SOURCE_DIR);
  const std::string design = slurp(root / "docs/DESIGN.md"), notebook = slurp(root / "docs/PERFORMANCE.md");
  ASSERT_FALSE(notebook.empty()) << "docs/PERFORMANCE.md is missing";
  static const std::regex dated(R"((^|\n)## 20[0-9][0-9]-[01][0-9]-[0-3][0-9]: )");
  EXPECT_TRUE(std::regex_search(notebook, dated)) << "docs/PERFORMANCE.md has no dated entry";
  for (const char* notebook_phrase : {"alternating rounds", "left out", "medians of"})
    EXPECT_EQ(design.find(notebook_phrase), std::string::npos)
        << "docs/DESIGN.md says \"" << notebook_phrase << "\": a measurement, for docs/PERFORMANCE.md";
}

}  // namespace
