// What a user asks for, parsed from text once (the command line, and any other front end):
// lists of numbers, normals, sweeps A:B:COUNT, model parameters. Each throws ArgumentError
// (files/error.h) naming the option and the value.
#pragma once

#include <glm/vec4.hpp>
#include <map>
#include <string>
#include <vector>

namespace hs {

// "a,b,c" into numbers for the option `option` (for messages). Throws ArgumentError
// naming the item that is not a finite number.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

// "n1,n2,n3,n4" for --normal. Throws ArgumentError naming the problem.
glm::dvec4 parse_normal(const std::string& text);

// "A:B:COUNT": COUNT offsets from A to B inclusive (COUNT 1: just A). Throws
// ArgumentError naming the problem.
std::vector<double> parse_sweep(const std::string& spec);

// What --offset, --sweep or --isovalues ask for (the one given; isovalues still as field values,
// before the complex is loaded). Throws ArgumentError for a bad A:B:COUNT, or
// --isovalues with a normal other than the default (0, 0, 0, 1).
std::vector<double> requested_offsets(double offset, const std::string& sweep, const std::string& isovalues,
                                      const glm::dvec4& normal);

// "NAME=VALUE" items of --param into a map. Throws ArgumentError naming the item.
std::map<std::string, double> parse_params(const std::vector<std::string>& items);

// What is wrong with the text `v` of an option whose value type is named `type` (CLI11's type
// names: FLOAT, INT, UINT, TEXT ...), or "" when nothing is: empty (CLI11 would read "" as 0),
// a number that is not finite, an integer out of range for 64 bits (CLI11 would clamp), an
// unsigned one negative. Text that is not a number at all is left to the parser to name.
std::string value_problem(const std::string& type, const std::string& v);

}  // namespace hs
