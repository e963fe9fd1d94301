// The command line's parsers and shared options: every value several commands take is parsed
// here, once, and checked for range and finiteness.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "complex/complex.h"
#include "engine/engine.h"
#include "files/messages.h"
#include "jobs/requests.h"

namespace hs::cli {

// --backend auto|opencl|serial (default auto), parsed into `backend` by a CLI11 transformer.
CLI::Option* add_backend_option(CLI::App* cmd, Backend& backend);
// --hue routed|vertex.
CLI::Option* add_hue_option(CLI::App* cmd, HueMode& hue);

// Prints one JSON value on a line of stdout (invalid UTF-8 in strings replaced, not fatal).
// The version of the commands' JSON (docs/schema.json): every object printed carries it as
// "schema". Raised when a key changes its type or meaning.
inline constexpr int kJsonSchema = 1;
void print_json(const nlohmann::ordered_json& j);

// --revalidate: validate the complex file in full even when it was validated before
// (complex/trusted_file.h); sets the process's trust policy.
CLI::Option* add_revalidate_option(CLI::App* cmd);

// Checks every value of every option of `app` and its subcommands before it is converted (call
// once every command is added): no value is empty (CLI11 would read "" as 0), a number is
// finite (no nan, no inf), an integer is in range for 64 bits (CLI11 would clamp) and an
// unsigned one not negative. The error names the option and the value.
void check_every_value(CLI::App& app);

}  // namespace hs::cli
