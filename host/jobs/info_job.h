// `hyperslice info` and `validate` as library calls: what a complex file holds and whether
// every invariant holds.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "complex/complex.h"
#include "complex/quality.h"
#include "complex/validate.h"
#include "engine/engine.h"
#include "topology/selfcheck.h"

namespace hs {

struct ComplexSummary {
  std::string file;
  TetComplex complex;
  Validation validation;
  std::optional<SelfCheck> check;  // with the self-check, of a valid complex
  double bytes_per_tet = 0.0;      // device-resident (engine/resident.h)
  MeshQuality quality;             // the tetrahedra's shape in R^4 (complex/quality.h)
};

// Loads the complex (FileError for a file that cannot be read) and validates it; with
// `selfcheck`, a valid complex's double points too, on `backend`.
ComplexSummary summarize_complex(const std::string& file, bool selfcheck = false, Backend backend = Backend::Auto);

// The info command's --json object and text; validate's --json object.
nlohmann::ordered_json to_json(const ComplexSummary& s);
std::string describe(const ComplexSummary& s);
nlohmann::ordered_json validation_json(const std::string& file, const Validation& v);

// The tetrahedra's shape in R^4 as JSON (info and mesh --json) and as one line of text.
nlohmann::ordered_json to_json(const MeshQuality& q);
std::string describe(const MeshQuality& q);

// The JSON object for a file that cannot be read: valid false, the error.
nlohmann::ordered_json unreadable_json(const std::string& file, const std::string& error);

}  // namespace hs
