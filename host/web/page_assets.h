// The page's parts, embedded at build time (host/CMakeLists.txt, cmake/embed_text.cmake): the
// template (web/page.html), its script (web/page.js) and the slicer (web/slicer_wasm.cpp
// compiled by emscripten into one script with its WebAssembly inline; empty in a build without
// emscripten).
#pragma once

namespace hs::page_assets {

extern const char kPageHtml[];
extern const char kPageJs[];
extern const char kSlicerJs[];

}  // namespace hs::page_assets
