// The trust boundary for complex files (docs/DESIGN.md, "What is checked when"): a file is
// validated in full once, and remembered as validated by its digest in the user's cache, never
// by anything inside the file that a crafted file could set. The engine's structural check
// (check_device_structure), the memory-safety guard, runs on every complex whatever the cache says.
#pragma once

#include <optional>
#include <string>

#include "complex/complex_file.h"
#include "complex/validate.h"

namespace hs {

// Bumped whenever validate() learns a new invariant: entries of older rules are not trusted.
constexpr int kValidationRules = 1;

struct TrustPolicy {
  bool revalidate = false;  // validate in full even when the cache remembers the file
  bool use_cache = true;    // read and write the cache at all
};
// Process-wide: the CLI sets it once from --revalidate (and HYPERSLICE_NO_CACHE=1 turns the cache off).
void set_trust_policy(const TrustPolicy& p);
TrustPolicy trust_policy();

// The cache's folder: $XDG_CACHE_HOME/hyperslice/validated, else $HOME/.cache/hyperslice/validated;
// empty when neither variable is set (then nothing is remembered).
std::string validation_cache_dir();

struct TrustedFile {
  ComplexFile file;
  Validation validation;  // as computed, or as the cache remembered it (topology, ok)
  bool cached = false;    // the validation came from the cache
  double validate_ms = 0.0;  // the full validation's time (0 when cached)
};

// ComplexFile::open, then the full validation (complex/validate.h) unless the cache remembers
// this file's key under the current rules and the policy allows; a valid file is remembered.
// Throws FileError for a file that cannot be read and "PATH: not a valid complex: <the first
// broken invariant>" for one that is not valid (never remembered). The cache's entries are
// only read from a folder the user owns that nobody else may write; an unreadable or malformed
// entry is a miss; a cache that cannot be written is skipped silently.
// With ComplexFile::Arrays::Engine (slice, timeline, view) the file comes back without its
// params; a first validation reads them once more to check them.
TrustedFile open_valid_complex(const std::string& path, ComplexFile::Arrays arrays = ComplexFile::Arrays::All);

// The validation the cache remembers for this file (ok, with its topology), unless the policy
// says revalidate; and remembering a valid one (an invalid one is never remembered).
std::optional<Validation> remembered_validation(const ComplexFile& f);
// The same by a file's key (ComplexFile::key, or Layout::key read from its header alone) and
// counts: for a reader that holds only some of the file's bytes.
std::optional<Validation> remembered_validation(const Digest& key, std::int64_t vertices, std::int64_t tets);
void remember_validation(const ComplexFile& f, const Validation& v);

// Facts computed from a validated file and remembered beside its validation (info's shape
// statistics), as JSON text; nullopt when not remembered (or the policy says revalidate).
std::optional<std::string> remembered_fact(const ComplexFile& f, const std::string& name);
void remember_fact(const ComplexFile& f, const std::string& name, const std::string& json_text);

}  // namespace hs
