#include "web/share_page.h"

#include <zlib.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "web/page_assets.h"

namespace hs {

namespace {

std::uint32_t fnv1a(const unsigned char* p, std::size_t n, std::uint32_t h = 0x811c9dc5u) {
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x01000193u;
  return h;
}

std::string base64(const std::string& in) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4 + in.size() / 57 + 1);
  std::size_t i = 0, line = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += digits[v >> 18], out += digits[(v >> 12) & 63], out += digits[(v >> 6) & 63], out += digits[v & 63];
    if (++line == 32) out += '\n', line = 0;  // lines of 128: an editor can open the page
  }
  if (i < in.size()) {
    const unsigned v = (unsigned char)in[i] << 16 | (i + 1 < in.size() ? (unsigned char)in[i + 1] << 8 : 0);
    out += digits[v >> 18], out += digits[(v >> 12) & 63];
    out += i + 1 < in.size() ? digits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// The template's next marker after `from` replaced; returns where the replacement ends, so that
// no text filled in (a script, the complex) is ever searched for the markers after it.
std::size_t fill(std::string& page, std::size_t from, const std::string& marker, const std::string& text) {
  const std::size_t at = page.find(marker, from);
  if (at == std::string::npos) throw std::logic_error("the page template lacks " + marker);
  page.replace(at, marker.size(), text);
  return at + text.size();
}

// JSON inside a <script> element: "</" would end it.
std::string script_safe(std::string s) {
  for (std::size_t at = 0; (at = s.find("</", at)) != std::string::npos; at += 3) s.replace(at, 2, "<\\/");
  return s;
}

std::string html_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

}  // namespace

bool have_page_slicer() { return page_assets::kSlicerJs[0] != '\0'; }

PagePayload pack_page_complex(const PageComplex& c) {
  if (c.tets > kMaxPageTets)
    throw std::length_error(std::to_string(c.tets) + " tetrahedra: a page carries at most " + std::to_string(kMaxPageTets));
  const std::size_t V = static_cast<std::size_t>(c.vertices), T = static_cast<std::size_t>(c.tets);
  std::string raw;
  raw.reserve(16 * V * (c.normal4 ? 2 : 1) + 32 * T);
  auto put = [&](const void* p, std::size_t n) { raw.append(static_cast<const char*>(p), n); };
  static_assert(sizeof(glm::vec4) == 16, "four floats");
  put(c.position, 16 * V);
  if (c.normal4) put(c.normal4, 16 * V);
  put(c.tet_vertices, 16 * T);
  put(c.glue, 16 * T);
  put(c.double_point_position.data(), 16 * c.double_point_position.size());
  put(c.double_point_triangles.data(), 4 * c.double_point_triangles.size());
  PagePayload p;
  p.bytes = raw.size();
  p.checksum = fnv1a(reinterpret_cast<const unsigned char*>(raw.data()), raw.size());
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  p.deflated.resize(size);
  if (compress2(reinterpret_cast<Bytef*>(p.deflated.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw std::runtime_error("zlib could not pack the complex");
  p.deflated.resize(size);
  return p;
}

std::string make_share_page(const PageComplex& c, PageFigures* figures) {
  if (!have_page_slicer())
    throw std::runtime_error("this build has no page slicer: install emscripten (Debian's package) and rebuild");
  const PagePayload payload = pack_page_complex(c);
  nlohmann::ordered_json meta;
  meta["title"] = c.name + ": hyperslice";
  meta["name"] = c.name;
  meta["vertices"] = c.vertices;
  meta["tets"] = c.tets;
  meta["exact_normals"] = c.normal4 != nullptr;
  meta["non_orientable"] = c.non_orientable;
  meta["bytes"] = payload.bytes;
  meta["checksum"] = payload.checksum;
  if (!c.field.empty()) meta["field"] = c.field, meta["field_scale"] = c.field_scale;
  if (c.has_default_offset) meta["default_offset"] = c.default_offset;
  meta["double_point_vertices"] = c.double_point_position.size();
  meta["double_point_triangles"] = c.double_point_triangles.size() / 3;
  if (!c.double_points_note.empty()) meta["double_points_note"] = c.double_points_note;
  meta["timeline"] = c.timeline;
  std::string page = page_assets::kPageHtml;
  const std::string text = base64(payload.deflated);
  // In the template's order.
  std::size_t at = fill(page, 0, "<title>HS_TITLE", "<title>" + html_text(c.name + ": hyperslice"));
  at = fill(page, at, "HS_META", script_safe(meta.dump()));
  at = fill(page, at, "HS_PAYLOAD", text);
  at = fill(page, at, "HS_SLICER", page_assets::kSlicerJs);
  fill(page, at, "HS_PAGE_SCRIPT", page_assets::kPageJs);
  if (figures) {
    figures->page_bytes = page.size();
    figures->payload_bytes = text.size();
    figures->packed_bytes = payload.bytes;
    figures->slicer_bytes = std::strlen(page_assets::kSlicerJs);
  }
  return page;
}

}  // namespace hs
