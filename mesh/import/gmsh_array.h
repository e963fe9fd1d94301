// An array Gmsh's C API allocated, freed by Gmsh (internal to hyperslice_import).
#pragma once

#include <cstddef>

#include "import/gmsh_library.h"

namespace hs::detail {

template <class T>
struct GmshArray {
  explicit GmshArray(GmshLibrary& g) : gmsh(g) {}
  ~GmshArray() {
    if (data) gmsh.gmshFree(data);
  }
  GmshArray(const GmshArray&) = delete;
  GmshArray& operator=(const GmshArray&) = delete;
  const T& operator[](std::size_t i) const { return data[i]; }
  const T* begin() const { return data; }
  const T* end() const { return data + size; }
  GmshLibrary& gmsh;
  T* data = nullptr;
  std::size_t size = 0;
};

}  // namespace hs::detail
