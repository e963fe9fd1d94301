#include "regina/regina_export.h"

#include <stdexcept>

#include <regina-normal/packet/container.h>
#include <regina-normal/triangulation/dim3.h>

#include "files/atomic_file.h"

namespace hs {

namespace {

regina::Triangulation<3> to_regina(const TetComplex& c) {
  regina::Triangulation<3> tri;
  const std::int64_t T = c.num_tets();
  std::vector<regina::Tetrahedron<3>*> tet(static_cast<std::size_t>(T));
  {
    for (std::int64_t t = 0; t < T; ++t) tet[static_cast<std::size_t>(t)] = tri.newTetrahedron();
    for (std::int64_t t = 0; t < T; ++t)
      for (int i = 0; i < 4; ++i) {
        const std::int32_t u = c.adj[4 * t + i];
        if (u < 0 || tet[static_cast<std::size_t>(t)]->adjacentTetrahedron(i)) continue;
        if (u >= T) throw std::invalid_argument("tetrahedron " + std::to_string(t) + " is glued to a tetrahedron out of range");
        const Perm& p = c.pmt[4 * t + i];
        const regina::Perm<4> gluing(p[0], p[1], p[2], p[3]);
        regina::Tetrahedron<3>* other = tet[static_cast<std::size_t>(u)];
        if (other->adjacentTetrahedron(gluing[i]))
          throw std::invalid_argument("tetrahedron " + std::to_string(t) + ", facet " + std::to_string(i) +
                                      ": its neighbour's facet is glued elsewhere");
        tet[static_cast<std::size_t>(t)]->join(i, other, gluing);
      }
  }
  // Regina's move constructor copies the skeleton's cached flags (valid_, ...) whether or not
  // they were computed, which UBSan reports as loads of uninitialized bools: computing the
  // skeleton here (it is needed anyway) makes them defined before the triangulation moves.
  (void)tri.isValid();
  return tri;
}

}  // namespace

ReginaSummary regina_summary(const TetComplex& c, bool isosig, bool isosig_simplified) {
  const regina::Triangulation<3> tri = to_regina(c);
  ReginaSummary s;
  s.tetrahedra = static_cast<long>(tri.size());
  s.valid = tri.isValid();
  s.orientable = tri.isOrientable();
  s.closed = tri.isClosed();
  if (isosig) s.isosig = tri.isoSig();
  // Homology on a simplified copy: the same manifold in a few tetrahedra, where Regina's
  // Smith normal form is instant (on the mesh itself it is dense and cubic: minutes and
  // gigabytes at tens of thousands of tetrahedra).
  regina::Triangulation<3> small(tri, false);
  small.simplifyToLocalMinimum();
  s.homology = small.homology().str();
  s.simplified_tetrahedra = static_cast<long>(small.size());
  if (isosig_simplified) s.isosig_simplified = small.isoSig();
  return s;
}

void write_regina_file(const TetComplex& c, const std::string& path) {
  auto packet = regina::make_packet(to_regina(c), c.provenance.empty() ? std::string("hyperslice complex") : c.provenance);
  write_file_atomically(path, [&](std::ostream& out) {
    if (!packet->save(out)) throw FileError(path, "Regina could not write the triangulation");
  });
}

nlohmann::ordered_json to_json(const ReginaSummary& s, const std::string& file, bool isosig, bool isosig_simplified,
                               const std::string& regina_file) {
  nlohmann::ordered_json j;
  j["file"] = file;
  j["tetrahedra"] = s.tetrahedra;
  if (isosig) j["isosig"] = s.isosig;
  j["homology_h1"] = s.homology;
  j["simplified_tetrahedra"] = s.simplified_tetrahedra;
  if (isosig_simplified) j["isosig_simplified"] = s.isosig_simplified;
  j["valid"] = s.valid;
  j["orientable"] = s.orientable;
  j["closed"] = s.closed;
  if (!regina_file.empty()) j["regina_file"] = regina_file;
  return j;
}

std::string describe(const ReginaSummary& s, const std::string& file, const std::string& regina_file) {
  std::string out = file + ": Regina reads " + std::to_string(s.tetrahedra) + " tetrahedra, " +
                    (s.valid ? "a valid" : "an invalid") + ", " + (s.closed ? "closed" : "bounded") + ", " +
                    (s.orientable ? "orientable" : "non-orientable") + " 3-manifold triangulation; H1 = " +
                    s.homology + " (homology of Regina's simplification to " +
                    std::to_string(s.simplified_tetrahedra) + " tetrahedra)\n";
  if (!regina_file.empty()) out += "  Regina data file: " + regina_file + "\n";
  return out;
}

}  // namespace hs
