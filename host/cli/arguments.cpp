#include "arguments.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hs::cli {

std::vector<double> parse_sweep(const std::string& spec) {
  const auto a = spec.find(':'), b = a == std::string::npos ? a : spec.find(':', a + 1);
  if (b == std::string::npos) throw std::invalid_argument("--sweep '" + spec + "': expected A:B:COUNT");
  double lo = 0, hi = 0;
  long count = 0;
  try {
    std::size_t u1 = 0, u2 = 0, u3 = 0;
    lo = std::stod(spec.substr(0, a), &u1);
    hi = std::stod(spec.substr(a + 1, b - a - 1), &u2);
    count = std::stol(spec.substr(b + 1), &u3);
    if (u1 != a || u2 != b - a - 1 || u3 != spec.size() - b - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--sweep '" + spec + "': A and B must be numbers and COUNT an integer");
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("--sweep '" + spec + "': A and B must be finite");
  if (count < 1 || count > 100000) throw std::invalid_argument("--sweep '" + spec + "': COUNT must be 1..100000");
  std::vector<double> out;
  for (long k = 0; k < count; ++k) out.push_back(count == 1 ? lo : lo + (hi - lo) * double(k) / double(count - 1));
  return out;
}

void parse_size(const std::string& text, int& w, int& h, int lo) {
  const auto x = text.find('x');
  std::size_t u1 = 0, u2 = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument("");
    w = std::stoi(text.substr(0, x), &u1);
    h = std::stoi(text.substr(x + 1), &u2);
  } catch (const std::exception&) {
    u1 = 0;
  }
  if (x == std::string::npos || u1 != x || u2 != text.size() - x - 1)
    throw std::invalid_argument("--size '" + text + "': expected WIDTHxHEIGHT");
  if (w < lo || h < lo || w > 8192 || h > 8192)
    throw std::invalid_argument("--size '" + text + "': width and height must be " + std::to_string(lo) + "..8192");
}

std::vector<StageTime> merge_stages(const std::vector<StageTime>& stages) {
  std::vector<StageTime> merged;
  for (const auto& st : stages) {
    auto it = std::find_if(merged.begin(), merged.end(), [&](const StageTime& m) { return m.name == st.name; });
    if (it == merged.end()) merged.push_back(st);
    else it->ms += st.ms;
  }
  return merged;
}

}  // namespace hs::cli
