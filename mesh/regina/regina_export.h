// The complex as a Regina triangulation (Regina's own library, Debian's regina-normal-dev):
// its isomorphism signature, its homology, and a Regina data file, so that a Regina user opens
// the triangulation, simplifies it and recognises the manifold. Regina's conventions are ours
// (docs/DESIGN.md, "The tet complex"): facet i is opposite vertex i, and the gluing across it
// maps vertex j of the tetrahedron to vertex pmt[j] of its neighbour, so no label changes.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "complex/complex.h"

namespace hs {

struct ReginaSummary {
  std::string isosig;      // Regina's isomorphism signature (the default type and encoding)
  std::string homology;    // H1, as Regina writes it: "3 Z", "0", "2 Z + Z_2"
  bool valid = false;      // Regina's isValid(): every vertex link a sphere or disc, ...
  bool orientable = false;
  bool closed = false;
  long tetrahedra = 0;
  long simplified_tetrahedra = 0;  // after Regina's simplifyToLocalMinimum (the homology's input)
  // The isomorphism signature of that simplified triangulation (seconds where the mesh's own
  // takes minutes): a signature of the same manifold, though not a canonical one (another mesh
  // of it may simplify to another triangulation).
  std::string isosig_simplified;
};

// What Regina's isoSig() of a T-tetrahedron mesh costs here, in seconds: quadratic, about 3.5
// minutes at 10,000 (measured 2 to 5 minutes at 8,000 to 11,000 tetrahedra).
inline double isosig_seconds_estimate(long tetrahedra) {
  const double n = double(tetrahedra) / 1e4;
  return 210.0 * n * n;
}

// Regina's reading of the complex; the isomorphism signature only with `isosig` (Regina
// tries every starting tetrahedron and labelling: quadratic in the size, seconds at a
// thousand tetrahedra, minutes at a few thousand). Throws std::invalid_argument for a complex
// whose gluings are inconsistent (validate() would refuse it first).
ReginaSummary regina_summary(const TetComplex& c, bool isosig, bool isosig_simplified = false);

// The export command's --json object (isosig only when it was asked for; regina_file when one
// was written) and its text.
nlohmann::ordered_json to_json(const ReginaSummary& s, const std::string& file, bool isosig, bool isosig_simplified,
                               const std::string& regina_file);
std::string describe(const ReginaSummary& s, const std::string& file, const std::string& regina_file);

// Writes the triangulation as a Regina data file (compressed XML, .rga), labelled with the
// complex's provenance, by files/atomic_file.h's rules. Throws FileError.
void write_regina_file(const TetComplex& c, const std::string& path);

}  // namespace hs
