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
#include "jobs/requests.h"

namespace hs::cli {

// --backend auto|opencl|serial (default auto), parsed into `backend` by a CLI11 transformer.
CLI::Option* add_backend_option(CLI::App* cmd, Backend& backend);
// --hue routed|vertex.
CLI::Option* add_hue_option(CLI::App* cmd, HueMode& hue);

// Prints one JSON value on a line of stdout (invalid UTF-8 in strings replaced, not fatal).
void print_json(const nlohmann::ordered_json& j);

// Checks every value of every option of `app` and its subcommands before it is converted (call
// once every command is added): no value is empty (CLI11 would read "" as 0), a number is
// finite (no nan, no inf), an integer is in range for 64 bits (CLI11 would clamp) and an
// unsigned one not negative. The error names the option and the value.
void check_every_value(CLI::App& app);

// A message for one line of stderr: control characters escaped (\n, \x1b), every quoted
// input ('...') longer than 200 characters cut to its first 200 with the count of the rest.
std::string one_line(const std::string& message);

// Whether an argument after the command names the file that stdout is (the same device and
// inode: /dev/stdout, /proc/self/fd/1, or the file it is redirected to).
bool names_stdout(int argc, char** argv);

// A line of progress on stderr: "[command] text".
void progress_line(const std::string& command, const std::string& text);

}  // namespace hs::cli
