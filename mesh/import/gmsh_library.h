// Gmsh's SDK, loaded at run time (internal to hyperslice_import).
//
// Why not linked: libgmsh carries its own copy of TetGen and exports its symbols
// (tetgenmesh::...), which would interpose on the TetGen that hyperslice meshes with (a crash
// in tetgenmesh::makepoint, seen here). Loaded with RTLD_LOCAL | RTLD_DEEPBIND, Gmsh binds to
// its own TetGen and hyperslice's TetGen never sees it. The C API (gmshc.h) keeps the seam to
// plain functions; every call checks Gmsh's error flag and throws Gmsh's last error.
#pragma once

#include <mutex>
#include <string>

#include <gmshc.h>

namespace hs::detail {

class GmshLibrary {
 public:
  // The loaded library; throws std::runtime_error with one line when libgmsh is not installed.
  static GmshLibrary& get();

#define HS_GMSH_FUNCTION(name) decltype(&::name) name = nullptr;
  HS_GMSH_FUNCTION(gmshInitialize)
  HS_GMSH_FUNCTION(gmshFinalize)
  HS_GMSH_FUNCTION(gmshFree)
  HS_GMSH_FUNCTION(gmshOptionSetNumber)
  HS_GMSH_FUNCTION(gmshOptionGetString)
  HS_GMSH_FUNCTION(gmshOpen)
  HS_GMSH_FUNCTION(gmshWrite)
  HS_GMSH_FUNCTION(gmshLoggerGetLastError)
  HS_GMSH_FUNCTION(gmshModelAdd)
  HS_GMSH_FUNCTION(gmshModelMeshGetNodes)
  HS_GMSH_FUNCTION(gmshModelMeshGetElementTypes)
  HS_GMSH_FUNCTION(gmshModelMeshGetElementsByType)
  HS_GMSH_FUNCTION(gmshModelMeshGetElementProperties)
  HS_GMSH_FUNCTION(gmshModelMeshGenerate)
  HS_GMSH_FUNCTION(gmshModelOccAddBox)
  HS_GMSH_FUNCTION(gmshModelOccAddCylinder)
  HS_GMSH_FUNCTION(gmshModelOccCut)
  HS_GMSH_FUNCTION(gmshModelOccSynchronize)
  HS_GMSH_FUNCTION(gmshViewGetTags)
  HS_GMSH_FUNCTION(gmshViewGetIndex)
  HS_GMSH_FUNCTION(gmshViewGetHomogeneousModelData)
  HS_GMSH_FUNCTION(gmshViewAdd)
  HS_GMSH_FUNCTION(gmshViewAddHomogeneousModelData)
  HS_GMSH_FUNCTION(gmshViewWrite)
#undef HS_GMSH_FUNCTION

  // Calls f(args..., &ierr) and throws std::runtime_error("Gmsh: <its last error>") when
  // ierr != 0.
  template <class F, class... A>
  auto call(F f, A... args) {
    int ierr = 0;
    if constexpr (std::is_void_v<decltype(f(args..., &ierr))>) {
      f(args..., &ierr);
      check(ierr);
    } else {
      auto r = f(args..., &ierr);
      check(ierr);
      return r;
    }
  }
  // A string Gmsh allocated, freed.
  std::string take(char* s);

 private:
  GmshLibrary();
  void check(int ierr);
};

// One Gmsh session at a time in this process (Gmsh's API is global state), initialized quietly
// and always finalized.
class GmshSession {
 public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
  GmshLibrary& gmsh;

 private:
  std::lock_guard<std::mutex> lock_;
};

}  // namespace hs::detail
