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

namespace hs::cli {

// "a,b,c" into numbers for the option `option` (for messages). Throws std::invalid_argument
// naming the item that is not a finite number.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

// "n1,n2,n3,n4" for --normal. Throws std::invalid_argument naming the problem.
glm::dvec4 parse_normal(const std::string& text);

// "A:B:COUNT": COUNT offsets from A to B inclusive (COUNT 1: just A). Throws
// std::invalid_argument naming the problem.
std::vector<double> parse_sweep(const std::string& spec);

// What --offset, --sweep or --isovalues ask for (the one given; isovalues still as field values,
// before the complex is loaded). Throws std::invalid_argument for a bad A:B:COUNT, or
// --isovalues with a normal other than the default (0, 0, 0, 1).
std::vector<double> requested_offsets(double offset, const std::string& sweep, const std::string& isovalues,
                                      const glm::dvec4& normal);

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
