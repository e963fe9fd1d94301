// The page of `hyperslice share` (web/share_page.h, jobs/share_job.h) as the host makes it: the
// packed complex unpacks to the arrays as the engine reads them, the page's parts are filled in
// and safe inside their elements, and a complex too large for a page is refused before anything
// is written. The page itself, in a browser, is tests/web/test_page.py.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "complex/complex_file.h"
#include "files/error.h"
#include "jobs/share_job.h"
#include "test_support.h"
#include "web/share_page.h"

namespace hs {
namespace {

namespace fs = std::filesystem;

std::string page_dir(const std::string& name) {
  const std::string d = std::string(HS_TEST_TMP) + "/page-" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The payload is zlib's format over the arrays in the order the page reads them, and its
// checksum is FNV-1a over exactly those bytes.
TEST(Page, ThePackedComplexUnpacksToTheEnginesArrays) {
  const std::string dir = page_dir("pack");
  save_complex(test::torus3(1000), dir + "/t.hsc");
  const ComplexFile f = ComplexFile::open(dir + "/t.hsc");
  const DeviceArrays d = f.arrays();
  const PagePayload p = pack_page_complex(page_complex(f, "t"));
  const std::size_t V = static_cast<std::size_t>(d.vertices), T = static_cast<std::size_t>(d.tets);
  const std::size_t normals = f.exact_normals() ? 16 * V : 0;
  ASSERT_EQ(p.bytes, 16 * V + normals + 32 * T);
  std::string raw(p.bytes, '\0');
  uLongf n = static_cast<uLongf>(raw.size());
  ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(raw.data()), &n, reinterpret_cast<const Bytef*>(p.deflated.data()),
                       static_cast<uLong>(p.deflated.size())),
            Z_OK);
  ASSERT_EQ(n, raw.size());
  EXPECT_EQ(std::memcmp(raw.data(), d.position, 16 * V), 0);
  if (normals) {
    EXPECT_EQ(std::memcmp(raw.data() + 16 * V, d.normal4, normals), 0);
  }
  EXPECT_EQ(std::memcmp(raw.data() + 16 * V + normals, d.tet_vertices, 16 * T), 0);
  EXPECT_EQ(std::memcmp(raw.data() + 16 * V + normals + 16 * T, d.glue, 16 * T), 0);
  std::uint32_t h = 0x811c9dc5u;
  for (const char c : raw) h = (h ^ static_cast<unsigned char>(c)) * 0x01000193u;
  EXPECT_EQ(h, p.checksum);
  EXPECT_LT(p.deflated.size(), p.bytes);
}

// Every part filled in; a name with markup stays text in the title and cannot end the
// description's script element.
TEST(Page, ThePartsAreFilledInAndStayInsideTheirElements) {
  if (!have_page_slicer()) GTEST_SKIP() << "this build has no page slicer (emscripten)";
  const std::string dir = page_dir("parts");
  save_complex(test::torus3(1000), dir + "/t.hsc");
  const ComplexFile f = ComplexFile::open(dir + "/t.hsc");
  PageComplex c = page_complex(f, "t");
  c.name = "a</script><b>";
  PageFigures figures;
  const std::string page = make_share_page(c, &figures);
  EXPECT_EQ(figures.page_bytes, page.size());
  for (const char* marker : {"HS_TITLE", "HS_META", "HS_PAYLOAD", "HS_SLICER", "HS_PAGE_SCRIPT"})
    EXPECT_EQ(page.find(std::string(">") + marker), std::string::npos) << marker;
  EXPECT_NE(page.find("<title>a&lt;/script&gt;&lt;b&gt;: hyperslice</title>"), std::string::npos);
  const std::size_t meta = page.find("<script id=\"hs-meta\"");
  ASSERT_NE(meta, std::string::npos);
  const std::size_t end = page.find("</script>", meta);
  EXPECT_NE(page.substr(meta, end - meta).find("a<\\/script><b>"), std::string::npos);
  EXPECT_NE(page.find("HsSlicer"), std::string::npos);  // the slicer's script is in
}

// Beyond the page's limit the job refuses with one line naming the file and the limit, and
// writes nothing.
TEST(Page, AComplexTooLargeForAPageIsRefusedBeforeAnythingIsWritten) {
  if (!have_page_slicer()) GTEST_SKIP() << "this build has no page slicer (emscripten)";
  const std::string dir = page_dir("large");
  save_complex(test::torus3(1000), dir + "/t.hsc");
  ShareJob job;
  job.file = dir + "/t.hsc";
  job.output = dir + "/page.html";
  job.max_tets = 1000;
  try {
    run_share_job(job);
    FAIL() << "no refusal";
  } catch (const FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(job.file), std::string::npos) << what;
    EXPECT_NE(what.find("too large for a page (at most 1000"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(job.output));
  job.max_tets = kMaxPageTets;
  const ShareReport r = run_share_job(job);
  EXPECT_TRUE(fs::exists(job.output));
  EXPECT_EQ(r.figures.page_bytes, fs::file_size(job.output));
  EXPECT_GT(r.timeline_intervals, 1u);
}

}  // namespace
}  // namespace hs
