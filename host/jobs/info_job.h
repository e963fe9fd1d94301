// `hyperslice info` and `validate` as library calls: what a complex file holds and whether
// every invariant holds.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "complex/complex.h"
#include "complex/complex_file.h"
#include "complex/quality.h"
#include "complex/validate.h"
#include "engine/engine.h"
#include "topology/selfcheck.h"

namespace hs {

struct ComplexSummary {
  std::string file;
  ComplexFile complex;      // the file as read (its counts, provenance and field; its arrays)
  Validation validation;
  bool validation_remembered = false;  // the cache remembered the validation (complex/trusted_file.h)
  std::optional<SelfCheck> check;  // with the self-check, of a valid complex
  double bytes_per_tet = 0.0;      // device-resident (engine/resident.h)
  double slice_peak_bytes = 0.0;   // a slice's peak: the file's bytes and slice_working_bytes
  MeshQuality quality;             // the tetrahedra's shape in R^4 (complex/quality.h)
};

// Reads the file (FileError for one that cannot be read) and validates it, or takes the
// validation and the shape statistics the cache remembers for these bytes (complex/trusted_file.h);
// with `selfcheck`, a valid complex's double points too, on `backend`.
ComplexSummary summarize_complex(const std::string& file, bool selfcheck = false, Backend backend = Backend::Auto);

// The info command's --json object and text; validate's --json object.
nlohmann::ordered_json to_json(const ComplexSummary& s);
std::string describe(const ComplexSummary& s);
nlohmann::ordered_json validation_json(const std::string& file, const Validation& v);

// The tetrahedra's shape in R^4 as JSON (info and mesh --json) and as one line of text.
nlohmann::ordered_json to_json(const MeshQuality& q);
// The inverse of to_json(MeshQuality) (null: infinite); nullopt for anything else.
std::optional<MeshQuality> quality_from_json(const nlohmann::json& j);
std::string describe(const MeshQuality& q);

// `hyperslice upgrade`: the file rewritten in the current format (complex/complex_file.h), to
// `output` or, when that is empty, in place (atomically: files/atomic_file.h). A file already
// in the current format and no output: nothing is written. Throws FileError.
struct UpgradeReport {
  std::string file, output;
  std::uint32_t version_read = 0, version_written = 0;  // 0 written: nothing to do
  std::uint64_t bytes_read = 0, bytes_written = 0;
};
UpgradeReport upgrade_complex_file(const std::string& file, const std::string& output = "");
nlohmann::ordered_json to_json(const UpgradeReport& r);
std::string describe(const UpgradeReport& r);

// The JSON object for a file that cannot be read: valid false, the error.
nlohmann::ordered_json unreadable_json(const std::string& file, const std::string& error);

}  // namespace hs
