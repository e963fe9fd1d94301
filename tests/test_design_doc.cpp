// The design document is in the repository, and every citation of it in the tree
// (docs/DESIGN.md, "Section") names a section that exists.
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

}  // namespace
