#include "render/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "common/colour.h"
#include "files/atomic_file.h"

namespace hs {

namespace {

// The built-in 5x7 font: seven rows of five bits (bit 4 = leftmost) per glyph. Lower-case
// letters are drawn as capitals.
struct Glyph {
  char c;
  std::uint8_t rows[7];
};
const Glyph kFont[] = {
    {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
    {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {',', {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}},
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
    {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},
    {'D', {0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
    {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},
    {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},
    {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
    {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},
    {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04}},
    {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    {'x', {0x00, 0x00, 0x11, 0x0A, 0x04, 0x0A, 0x11}},
};

const std::uint8_t* glyph(char c) {
  if (c >= 'a' && c <= 'z' && c != 'x') c = static_cast<char>(c - 'a' + 'A');
  for (const Glyph& g : kFont)
    if (g.c == c) return g.rows;
  return nullptr;
}

void put_pixel(Image& img, int x, int y, std::uint32_t rgba) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = img.at(x, y);
  for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>((rgba >> (8 * k)) & 0xFF);
}

}  // namespace

Image::Image(int w, int h, std::uint32_t fill) : width(w), height(h), rgba(4 * static_cast<std::size_t>(w) * h) {
  for (std::size_t i = 0; i < rgba.size(); i += 4)
    for (int k = 0; k < 4; ++k) rgba[i + k] = static_cast<std::uint8_t>((fill >> (8 * k)) & 0xFF);
}

void write_png(const Image& img, const std::string& path, OutputSet* set) {
  write_output(path, [&](std::ostream& out) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) throw FileError(path, "libpng could not start");
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      throw FileError(path, "libpng failed to encode the image");
    }
    png_set_write_fn(
        png, &out,
        [](png_structp p, png_bytep data, png_size_t n) {
          static_cast<std::ostream*>(png_get_io_ptr(p))->write(reinterpret_cast<const char*>(data), std::streamsize(n));
        },
        [](png_structp p) { static_cast<std::ostream*>(png_get_io_ptr(p))->flush(); });
    png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
                 PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < img.height; ++y) png_write_row(png, const_cast<png_bytep>(img.at(0, y)));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
  }, set);
}

Image read_png(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw FileError(path, "cannot open");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  Image img;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(f);
    throw FileError(path, "not a readable PNG");
  }
  png_init_io(png, f);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  img = Image(static_cast<int>(png_get_image_width(png, info)), static_cast<int>(png_get_image_height(png, info)));
  for (int y = 0; y < img.height; ++y) png_read_row(png, img.at(0, y), nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return img;
}

void draw_text(Image& img, int x, int y, const std::string& text, std::uint32_t rgba, int scale) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::uint8_t* g = glyph(text[i]);
    if (!g) continue;
    const int x0 = x + static_cast<int>(i) * 6 * scale;
    for (int r = 0; r < 7; ++r)
      for (int c = 0; c < 5; ++c)
        if (g[r] & (1 << (4 - c)))
          for (int dy = 0; dy < scale; ++dy)
            for (int dx = 0; dx < scale; ++dx) put_pixel(img, x0 + c * scale + dx, y + r * scale + dy, rgba);
  }
}

void draw_colour_bar(Image& img, bool folded) {
  const int scale = std::max(1, img.height / 360);
  const int w = std::max(8, img.width / 60), h = img.height / 2;
  const int x0 = img.width - w - 8 * scale - 6 * 3 * scale * 2, y0 = (img.height - h) / 2;
  for (int y = 0; y < h; ++y) {
    const float theta = (folded ? 0.5f : 1.0f) * HS_PI * float(h - 1 - y) / float(h - 1);
    const std::uint32_t c = hs_angle_rgba(theta);
    for (int x = 0; x < w; ++x) put_pixel(img, x0 + x, y0 + y, c);
  }
  const std::uint32_t white = 0xFFE0E0E0u;
  const int tx = x0 + w + 4 * scale;
  draw_text(img, tx, y0 - 3 * scale, folded ? "PI/2" : "PI", white, scale);
  draw_text(img, tx, y0 + h / 2 - 3 * scale, folded ? "PI/4" : "PI/2", white, scale);
  draw_text(img, tx, y0 + h - 4 * scale, "0", white, scale);
}

Image contact_sheet(const std::vector<Image>& frames, int columns, int shrink) {
  if (frames.empty()) return Image(1, 1);
  const int fw = frames[0].width / shrink, fh = frames[0].height / shrink;
  const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
  Image sheet(fw * std::min<int>(columns, static_cast<int>(frames.size())), fh * rows, 0xFF000000u);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const int ox = static_cast<int>(k % columns) * fw, oy = static_cast<int>(k / columns) * fh;
    for (int y = 0; y < fh; ++y)
      for (int x = 0; x < fw; ++x) {
        unsigned sum[4] = {0, 0, 0, 0};
        for (int dy = 0; dy < shrink; ++dy)
          for (int dx = 0; dx < shrink; ++dx) {
            const std::uint8_t* p = frames[k].at(x * shrink + dx, y * shrink + dy);
            for (int c = 0; c < 4; ++c) sum[c] += p[c];
          }
        std::uint8_t* q = sheet.at(ox + x, oy + y);
        for (int c = 0; c < 4; ++c) q[c] = static_cast<std::uint8_t>(sum[c] / unsigned(shrink * shrink));
      }
  }
  return sheet;
}

}  // namespace hs
