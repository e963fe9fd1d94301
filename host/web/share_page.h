// One self-contained HTML page that slices a complex itself (docs/DESIGN.md, "The page"): the
// complex's arrays, packed; the page's slicer (web/slicer_wasm.cpp: the engine's sequential path
// compiled to WebAssembly by emscripten, embedded in this build); its script and the timeline.
// Opens from disk in a current browser, no network and no server.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

namespace hs {

// The most tetrahedra a page carries: 2^21. The page holds the complex four times while it
// opens (the payload's text, its bytes, the slicer's copy and the slicer's resident complex,
// about 40 + 45 + 32 + 70 bytes per tetrahedron) in a WebAssembly memory of at most 2 GiB, and
// a page of more than about 60 MB (the payload at 2^21 tetrahedra) takes longer to open than a
// reader waits.
constexpr std::int64_t kMaxPageTets = std::int64_t(1) << 21;

// Whether this build embeds the page's slicer (emscripten was found when it was built).
bool have_page_slicer();

// What the page carries: the complex's arrays in the device form (as the engine reads them),
// viewed, not copied.
struct PageComplex {
  std::int64_t vertices = 0, tets = 0;
  const glm::vec4* position = nullptr;
  const glm::vec4* normal4 = nullptr;  // null unless the complex has exact 4-normals
  const std::int32_t* tet_vertices = nullptr;
  const std::uint32_t* glue = nullptr;
  bool non_orientable = false;
  std::string name;                       // shown as the page's title
  std::string field;                      // a graph complex's field, else empty
  double field_scale = 1.0;
  nlohmann::ordered_json timeline;        // timeline --json's "timeline" along w (the merged intervals), or null
  double default_offset = 0.0;            // where the page opens
  bool has_default_offset = false;
  // The double-point surface in R^4 of an immersed complex (the self-check's), which the page
  // cuts by each hyperplane into the section's self-intersection curves; empty where embedded.
  std::vector<glm::vec4> double_point_position;
  std::vector<std::uint32_t> double_point_triangles;  // three vertex ids each
  std::string double_points_note;  // why there are none, where the self-check did not run
};

struct PageFigures {
  std::size_t page_bytes = 0, payload_bytes = 0, packed_bytes = 0, slicer_bytes = 0;
};

// The page's HTML. Throws std::length_error beyond kMaxPageTets and std::runtime_error where
// this build has no slicer (have_page_slicer()).
std::string make_share_page(const PageComplex& c, PageFigures* figures = nullptr);

// The packed complex the page carries, before base64: the arrays (position f32[4V], normal4
// f32[4V] where exact, tetrahedra i32[4T], gluing words u32[4T], then the double-point
// surface's positions f32[4D] and triangles u32[3F], little-endian) deflated in
// zlib's format (what the browser's DecompressionStream("deflate") reads), and FNV-1a over the
// arrays' bytes, which the page checks. Exposed for the tests.
struct PagePayload {
  std::string deflated;
  std::size_t bytes = 0;
  std::uint32_t checksum = 0;
};
PagePayload pack_page_complex(const PageComplex& c);

}  // namespace hs
