// RGBA8 images: PNG files, a bitmap font for captions, the colour bar, contact sheets.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "files/atomic_file.h"

namespace hs {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 at the top
  Image() = default;
  Image(int w, int h, std::uint32_t fill = 0xFF000000u);
  std::uint8_t* at(int x, int y) { return &rgba[4 * (static_cast<std::size_t>(y) * width + x)]; }
  const std::uint8_t* at(int x, int y) const { return &rgba[4 * (static_cast<std::size_t>(y) * width + x)]; }
};

// Writes a PNG (8-bit RGBA) by the rules of files/atomic_file.h (into `set` when given).
// Throws FileError.
void write_png(const Image& img, const std::string& path, OutputSet* set = nullptr);
// Reads a PNG into RGBA8. Throws FileError.
Image read_png(const std::string& path);

// Draws text with the built-in 5x7 font, `scale` pixels per font pixel, top-left at (x, y).
// Characters without a glyph are drawn as blanks.
void draw_text(Image& img, int x, int y, const std::string& text, std::uint32_t rgba, int scale = 2);
// A vertical colour bar of the orientation angle, theta = 0 at the bottom to pi at the top,
// with labels, at the image's right edge; folded: min(theta, pi - theta), 0 to pi/2.
void draw_colour_bar(Image& img, bool folded = false);
// Frames tiled `columns` wide, each reduced by `shrink` (box filter).
Image contact_sheet(const std::vector<Image>& frames, int columns, int shrink);

}  // namespace hs
