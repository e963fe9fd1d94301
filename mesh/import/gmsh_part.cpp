#include "import/gmsh_part.h"

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "files/atomic_file.h"
#include "import/helper_process.h"

namespace hs {

void make_gmsh_part(const std::string& path, const GmshPartOptions& o) {
  if (!(o.size >= 0.005 && o.size <= 1.0)) throw std::invalid_argument("--size must be 0.005..1, got " + std::to_string(o.size));
  if (o.msh_version != 2 && o.msh_version != 4)
    throw std::invalid_argument("--msh-version must be 2 or 4, got " + std::to_string(o.msh_version));
  check_output_path(path);
  // Gmsh writes the file itself: into a scratch folder, then into place by our rules.
  detail::ScratchFolder scratch;
  const std::string made = scratch.file("part.msh");
  std::ostringstream size;
  size.precision(17);
  size << o.size;
  detail::run_helper("hyperslice-gmsh", {"part", made, size.str(), std::to_string(o.msh_version), o.binary ? "1" : "0"},
                     scratch, "Gmsh");
  std::ifstream in(made, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throw std::runtime_error("Gmsh wrote no mesh");
  write_file_atomically(path, [&](std::ostream& f) { f.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

}  // namespace hs
