// Parsers for command-line values several commands share.
#pragma once

#include <string>
#include <vector>

#include "engine/engine.h"

namespace hs::cli {

// "A:B:COUNT": COUNT offsets from A to B inclusive (COUNT 1: just A). Throws
// std::invalid_argument naming the problem.
std::vector<double> parse_sweep(const std::string& spec);

// "WIDTHxHEIGHT" with both sides within [lo, 8192]. Throws std::invalid_argument.
void parse_size(const std::string& text, int& width, int& height, int lo = 16);

// Stages with the same name (the several readbacks of one slice) summed into one.
std::vector<StageTime> merge_stages(const std::vector<StageTime>& stages);

}  // namespace hs::cli
