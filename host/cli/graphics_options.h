// Parsers of the graphics commands (render, demo, view).
#pragma once

#include <string>

#include "render/renderer.h"

namespace hs::cli {

// "WIDTHxHEIGHT" with both sides within [lo, 8192]. Throws std::invalid_argument.
void parse_size(const std::string& text, int& width, int& height, int lo = 16);

// "AZ,EL[,DIST]": degrees, degrees, a positive distance. Throws std::invalid_argument.
CameraView parse_camera(const std::string& text);

}  // namespace hs::cli
