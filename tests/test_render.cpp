// Pictures: headless rendering without X, colours that follow the angle, a golden image.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "engine/engine.h"
#include "render/renderer.h"
#include "test_support.h"

namespace hs {
namespace {

Renderer& renderer() {
  static Renderer r(160, 120);
  return r;
}

Surface sphere_section(double d, int level = 3) {
  Surface s;
  make_engine(test::sphere3(level), {Backend::Serial})->slice(Hyperplane::make({0, 0, 0, 1}, d), s);
  return s;
}

Camera unit_camera() {
  Camera cam;
  cam.frame(glm::vec3(-1.0f), glm::vec3(1.0f));
  return cam;
}

struct Stats {
  double r = 0, g = 0, b = 0;
  std::int64_t lit = 0;
};

// Mean colour of the pixels that are not background.
Stats lit_pixels(const Image& img) {
  Stats st;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.at(x, y);
      if (p[0] + p[1] + p[2] < 60) continue;
      st.r += p[0], st.g += p[1], st.b += p[2];
      ++st.lit;
    }
  if (st.lit) st.r /= double(st.lit), st.g /= double(st.lit), st.b /= double(st.lit);
  return st;
}

TEST(Render, HeadlessPictureOfTheRequestedSizeShowsTheSection) {
  const Image img = renderer().render(sphere_section(0.0), unit_camera());
  EXPECT_EQ(img.width, 160);
  EXPECT_EQ(img.height, 120);
  const Stats st = lit_pixels(img);
  EXPECT_GT(st.lit, 160 * 120 / 10);
  // The equator of S^3 meets w = 0 at the orientation angle pi/2: blue.
  EXPECT_GT(st.b, 1.5 * st.r);
  EXPECT_GT(st.b, 1.5 * st.g);
}

TEST(Render, ColoursFollowTheOrientationAngle) {
  // Near the pole the normal is close to n (angle near 0): red through magenta.
  const Stats red = lit_pixels(renderer().render(sphere_section(0.95), unit_camera()));
  ASSERT_GT(red.lit, 20);
  EXPECT_GT(red.r, 1.3 * red.g);
  EXPECT_GT(red.r, red.b);
  // Near the other pole it is close to -n (angle near pi): green through cyan.
  const Stats green = lit_pixels(renderer().render(sphere_section(-0.95), unit_camera()));
  ASSERT_GT(green.lit, 20);
  EXPECT_GT(green.g, 1.3 * green.r);
  EXPECT_GT(green.g, green.b);
}

TEST(Render, EmptySectionIsBackgroundOnly) {
  const Stats st = lit_pixels(renderer().render(sphere_section(1.5), unit_camera()));
  EXPECT_EQ(st.lit, 0);
}

// A small golden image, checked on the Mesa it was made with (Debian 12's 22.3.6, llvmpipe):
// other rasterizers differ in edge pixels, so elsewhere the test is skipped, saying why.
TEST(Render, MatchesTheGoldenImageOnPinnedMesa) {
  Renderer small(96, 72);
  if (small.gl_renderer().find("llvmpipe") == std::string::npos ||
      small.gl_version().find("Mesa 22.3.6") == std::string::npos)
    GTEST_SKIP() << "golden image made on llvmpipe, Mesa 22.3.6; this is " << small.gl_renderer() << ", "
                 << small.gl_version();
  Camera cam = unit_camera();
  cam.azimuth = -35.0f;
  cam.elevation = 30.0f;
  const Image img = small.render(sphere_section(0.3, 2), cam);
  const std::string golden = std::string(HS_SOURCE_DIR) + "/tests/golden/sphere3_level2_w0.3.png";
  if (std::getenv("HS_UPDATE_GOLDEN")) {
    // A new picture beside the build, never compared with itself: copy it over the golden
    // file by hand after looking at it.
    const std::string fresh = std::string(HS_TEST_TMP) + "/sphere3_level2_w0.3.new.png";
    write_png(img, fresh);
    GTEST_SKIP() << "HS_UPDATE_GOLDEN: wrote " << fresh << "; look at it, then copy it to " << golden;
  }
  const Image want = read_png(golden);
  ASSERT_EQ(want.width, img.width);
  ASSERT_EQ(want.height, img.height);
  double diff = 0.0;
  std::int64_t off = 0;
  for (std::size_t i = 0; i < img.rgba.size(); ++i) {
    const int d = std::abs(int(img.rgba[i]) - int(want.rgba[i]));
    diff += d;
    off += d > 32;
  }
  EXPECT_LT(diff / double(img.rgba.size()), 2.0);
  EXPECT_LT(double(off) / double(img.rgba.size()), 0.02);
}

TEST(Render, PngRoundTripTextAndContactSheet) {
  Image img(40, 30, 0xFF102030u);
  draw_text(img, 2, 2, "W0 = 2.9", 0xFFFFFFFFu, 1);
  int white = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) white += img.at(x, y)[0] == 255;
  EXPECT_GT(white, 20);
  std::filesystem::create_directories(HS_TEST_TMP);
  const std::string path = std::string(HS_TEST_TMP) + "/img.png";
  write_png(img, path);
  const Image back = read_png(path);
  EXPECT_EQ(back.rgba, img.rgba);
  const Image sheet = contact_sheet({img, img, img}, 2, 2);
  EXPECT_EQ(sheet.width, 40);
  EXPECT_EQ(sheet.height, 30);
}

// The colour bar runs from theta = 0 (red, bottom) to pi (green, top); folded, for a
// non-orientable manifold, from 0 to pi/2 (blue at the top).
TEST(Render, ColourBarFoldsForNonOrientableManifolds) {
  for (bool folded : {false, true}) {
    Image img(400, 300, 0xFF000000u);
    draw_colour_bar(img, folded);
    // The bar's column: the first lit pixel of the middle row from the left.
    int x = 0;
    while (x < img.width && img.at(x, img.height / 2)[3] == 255 && img.at(x, img.height / 2)[0] == 0 &&
           img.at(x, img.height / 2)[1] == 0 && img.at(x, img.height / 2)[2] == 0)
      ++x;
    ASSERT_LT(x, img.width);
    int top = 0;
    while (top < img.height && img.at(x + 1, top)[0] + img.at(x + 1, top)[1] + img.at(x + 1, top)[2] == 0) ++top;
    const std::uint8_t* p = img.at(x + 1, top + 1);
    if (folded) {
      EXPECT_GT(p[2], 200) << "blue at pi/2";
      EXPECT_LT(p[1], 60);
    } else {
      EXPECT_GT(p[1], 200) << "green at pi";
      EXPECT_LT(p[2], 60);
    }
  }
}

TEST(Render, BadSizeAndCamera) {
  EXPECT_THROW(Renderer(0, 10), std::runtime_error);
  // The camera's text form is the command line's (Cli.RenderBadInput); the view it gives keeps
  // the framed distance unless one is named.
  Camera c;
  c.distance = 3.0f;
  c.set_view({15.0f, 25.0f, 0.0f});
  EXPECT_EQ(c.azimuth, 15.0f);
  EXPECT_EQ(c.elevation, 25.0f);
  EXPECT_EQ(c.distance, 3.0f);
  c.set_view({15.0f, 25.0f, 7.0f});
  EXPECT_EQ(c.distance, 7.0f);
}

}  // namespace
}  // namespace hs
