// Models from description files: a TOML file (toml++) names the three coordinates of P with
// their ranges and how each pair of faces is identified, the immersion phi : P -> R^4 as four
// formulas (muparser; constants _pi and _e; the parameters and the axis names are variables),
// parameters with defaults, and constraints with messages:
//
//   name = "..."
//   [parameters]            r = 2.0           (defaults; --param NAME=VALUE overrides)
//   [[axis]]                name = "u"        (exactly three, in order)
//                           range = ["0", "2*_pi"]    (numbers or formulas of the parameters)
//                           faces = "periodic" | "free" | "flip <other axis>"
//   [immersion]             x = "..." y = "..." z = "..." w = "..."
//   [require]               "a > r + 2" = "why it must hold"
//
// periodic: the two faces identified by translation; free: both are boundary of the manifold;
// flip v: translation composed with the reflection of axis v about the middle of its range
// (orientation-reversing). phi must agree on identified points: it is checked at sample points
// of every identified pair. The derivatives are central finite differences.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "meshing/model.h"

namespace hs {

// Reads and checks a description file. `overrides` set parameters the file declares. Throws
// FileError "PATH: <key>: <problem>" for every problem of the file (syntax with its line and
// column, an unknown or missing key, a formula that does not parse with its position, an
// unknown variable, an empty range, a failed constraint with its message, phi disagreeing on
// an identified pair with the pair, the point and the mismatch), and for an override of a
// parameter the file does not declare.
Model load_model_description(const std::string& path, const std::map<std::string, double>& overrides = {});

struct DescribedModel {
  std::string file;  // path of the description
  std::string name;  // its name key
};

// The descriptions (*.toml) in `folder`, sorted by file name, each with its name; files that do
// not load are listed with the error instead of a name. Throws FileError when the folder
// cannot be read.
std::vector<DescribedModel> list_model_descriptions(const std::string& folder);

// The folder of the shipped examples (mesh/models of the source tree).
std::string shipped_models_folder();

}  // namespace hs
