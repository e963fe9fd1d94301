// Built only with -DHS_WITH_GMSH=ON.
#ifdef HS_WITH_GMSH
#include "import/gmsh_library.h"

#include <dlfcn.h>

#include <stdexcept>

namespace hs::detail {

namespace {

std::mutex session_mutex;

int open_flags() {
  // AddressSanitizer refuses RTLD_DEEPBIND; without it Gmsh still reads meshes (its TetGen is
  // only used to mesh), so the sanitizer build loads it plainly.
#if defined(__SANITIZE_ADDRESS__)
  return RTLD_NOW | RTLD_LOCAL;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return RTLD_NOW | RTLD_LOCAL;
#else
  return RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND;
#endif
#else
  return RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND;
#endif
}

}  // namespace

GmshLibrary& GmshLibrary::get() {
  static GmshLibrary library;
  return library;
}

GmshLibrary::GmshLibrary() {
  void* h = nullptr;
  for (const char* name : {"libgmsh.so.4.8", "libgmsh.so"})
    if ((h = ::dlopen(name, open_flags()))) break;
  if (!h)
    throw std::runtime_error("Gmsh's library (libgmsh.so.4.8) is not installed: install the Debian package libgmsh-dev "
                             "(scripts/setup.sh) to read .msh files");
  auto load = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(::dlsym(h, name));
    if (!fn) throw std::runtime_error(std::string("Gmsh's library lacks ") + name + ": this build expects Gmsh 4.8");
  };
#define HS_GMSH_LOAD(name) load(name, #name);
  HS_GMSH_LOAD(gmshInitialize)
  HS_GMSH_LOAD(gmshFinalize)
  HS_GMSH_LOAD(gmshFree)
  HS_GMSH_LOAD(gmshOptionSetNumber)
  HS_GMSH_LOAD(gmshOptionGetString)
  HS_GMSH_LOAD(gmshOpen)
  HS_GMSH_LOAD(gmshWrite)
  HS_GMSH_LOAD(gmshLoggerGetLastError)
  HS_GMSH_LOAD(gmshModelAdd)
  HS_GMSH_LOAD(gmshModelMeshGetNodes)
  HS_GMSH_LOAD(gmshModelMeshGetElementTypes)
  HS_GMSH_LOAD(gmshModelMeshGetElementsByType)
  HS_GMSH_LOAD(gmshModelMeshGetElementProperties)
  HS_GMSH_LOAD(gmshModelMeshGenerate)
  HS_GMSH_LOAD(gmshModelOccAddBox)
  HS_GMSH_LOAD(gmshModelOccAddCylinder)
  HS_GMSH_LOAD(gmshModelOccCut)
  HS_GMSH_LOAD(gmshModelOccSynchronize)
  HS_GMSH_LOAD(gmshViewGetTags)
  HS_GMSH_LOAD(gmshViewGetIndex)
  HS_GMSH_LOAD(gmshViewGetHomogeneousModelData)
  HS_GMSH_LOAD(gmshViewAdd)
  HS_GMSH_LOAD(gmshViewAddHomogeneousModelData)
  HS_GMSH_LOAD(gmshViewWrite)
#undef HS_GMSH_LOAD
}

std::string GmshLibrary::take(char* s) {
  std::string out = s ? s : "";
  if (s) gmshFree(s);
  return out;
}

void GmshLibrary::check(int ierr) {
  if (ierr == 0) return;
  char* text = nullptr;
  int ignored = 0;
  gmshLoggerGetLastError(&text, &ignored);
  std::string message = take(text);
  throw std::runtime_error("Gmsh: " + (message.empty() ? "error " + std::to_string(ierr) : message));
}

GmshSession::GmshSession() : gmsh(GmshLibrary::get()), lock_(session_mutex) {
  gmsh.call(gmsh.gmshInitialize, 0, nullptr, 0);
  gmsh.call(gmsh.gmshOptionSetNumber, "General.Terminal", 0.0);
  gmsh.call(gmsh.gmshOptionSetNumber, "General.Verbosity", 0.0);
}

GmshSession::~GmshSession() {
  int ierr = 0;
  gmsh.gmshFinalize(&ierr);
}

}  // namespace hs::detail

#endif  // HS_WITH_GMSH
