#include "jobs/requests.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "files/error.h"

namespace hs {

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> v;
  if (text.empty() || text.back() == ',')
    throw ArgumentError(option + " '" + text + "': an empty item (a trailing comma?)");
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(x))
      throw ArgumentError(option + " '" + text + "': '" + item + "' is not a number");
    v.push_back(x);
  }
  return v;
}

glm::dvec4 parse_normal(const std::string& text) {
  const std::vector<double> v = parse_number_list(text, "--normal");
  if (v.size() != 4) throw ArgumentError("--normal '" + text + "': expected four numbers n1,n2,n3,n4");
  return {v[0], v[1], v[2], v[3]};
}

std::vector<double> parse_sweep(const std::string& spec) {
  const auto a = spec.find(':'), b = a == std::string::npos ? a : spec.find(':', a + 1);
  if (b == std::string::npos) throw ArgumentError("--sweep '" + spec + "': expected A:B:COUNT");
  double lo = 0, hi = 0;
  long count = 0;
  try {
    std::size_t u1 = 0, u2 = 0, u3 = 0;
    lo = std::stod(spec.substr(0, a), &u1);
    hi = std::stod(spec.substr(a + 1, b - a - 1), &u2);
    count = std::stol(spec.substr(b + 1), &u3);
    if (u1 != a || u2 != b - a - 1 || u3 != spec.size() - b - 1) throw ArgumentError("");
  } catch (const std::exception&) {
    throw ArgumentError("--sweep '" + spec + "': A and B must be numbers and COUNT an integer");
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw ArgumentError("--sweep '" + spec + "': A and B must be finite");
  if (count < 1 || count > 100000) throw ArgumentError("--sweep '" + spec + "': COUNT must be 1..100000");
  std::vector<double> out;
  for (long k = 0; k < count; ++k) out.push_back(count == 1 ? lo : lo + (hi - lo) * double(k) / double(count - 1));
  return out;
}

std::vector<double> requested_offsets(double offset, const std::string& sweep, const std::string& isovalues,
                                      const glm::dvec4& normal) {
  if (!isovalues.empty() && normal != glm::dvec4(0, 0, 0, 1))
    throw ArgumentError("--isovalues cuts by w = K f: it takes the default --normal 0,0,0,1");
  if (!sweep.empty()) return parse_sweep(sweep);
  if (!isovalues.empty()) return parse_sweep(isovalues);
  return {offset};
}

std::map<std::string, double> parse_params(const std::vector<std::string>& items) {
  std::map<std::string, double> out;
  for (const auto& s : items) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw ArgumentError("--param '" + s + "': expected NAME=VALUE");
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(s.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() - eq - 1)
      throw ArgumentError("--param '" + s + "': '" + s.substr(eq + 1) + "' is not a number");
    out[s.substr(0, eq)] = v;
  }
  return out;
}


std::string value_problem(const std::string& type, const std::string& v) {
  if (v.empty()) return "an empty value";
  const bool is_float = type.rfind("FLOAT", 0) == 0, is_int = type.rfind("INT", 0) == 0,
             is_uint = type.rfind("UINT", 0) == 0;
  if (!is_float && !is_int && !is_uint) return "";
  errno = 0;
  char* end = nullptr;
  if (is_float) {
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end) return "";  // not a number at all: CLI11 says so itself
    if (!std::isfinite(x) || errno == ERANGE) return "'" + v + "' is not a finite number";
    return "";
  }
  if (is_uint && v.find('-') != std::string::npos) return "'" + v + "' is negative";
  if (is_uint) (void)std::strtoull(v.c_str(), &end, 0);
  else (void)std::strtoll(v.c_str(), &end, 0);
  if (errno == ERANGE) return "'" + v + "' is out of range (64-bit integers)";
  return "";
}

}  // namespace hs
