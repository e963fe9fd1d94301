#include "cli/options.h"

#include "files/error.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace hs::cli {

CLI::Option* add_backend_option(CLI::App* cmd, Backend& backend) {
  static const std::map<std::string, Backend> names{
      {"auto", Backend::Auto}, {"opencl", Backend::OpenCL}, {"serial", Backend::Serial}};
  backend = Backend::Auto;
  return cmd->add_option("--backend", backend,
                         "auto (each slice on the faster path for its size: serial for small sections, else "
                         "OpenCL; the output's backend names the path that ran), opencl (PoCL on the CPU by "
                         "default) or serial")
      ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
      ->default_str("auto");
}

CLI::Option* add_hue_option(CLI::App* cmd, HueMode& hue) {
  static const std::map<std::string, HueMode> names{
      {"auto", HueMode::Auto}, {"routed", HueMode::Routed}, {"vertex", HueMode::Vertex}};
  return cmd->add_option("--hue", hue,
                         "auto (vertex where the complex has the immersion's exact 4-normals, else routed), routed "
                         "(4-normals gathered around the edge) or vertex (the paper's: vertex 4-normals interpolated)")
      ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
      ->default_str("auto");
}

void print_json(const nlohmann::ordered_json& j) {
  std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
}

namespace {

std::string check_value(const std::string& type, const std::string& v) {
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

}  // namespace

void check_every_value(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    if (o->get_type_size() == 0) continue;  // a flag
    const std::string type = o->get_type_name();
    o->check(CLI::Validator([type](std::string& v) { return check_value(type, v); }, "", "value"));
  }
  for (CLI::App* sub : app.get_subcommands({})) check_every_value(*sub);
}

std::string one_line(const std::string& message) {
  constexpr std::size_t kQuoted = 200;
  std::string out;
  std::size_t quote_start = std::string::npos;  // where the open quote's text begins in `out`
  for (std::size_t i = 0; i < message.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(message[i]);
    if (c == '\'' ) {
      if (quote_start == std::string::npos) quote_start = out.size() + 1;
      else {
        const std::size_t length = out.size() - quote_start;
        if (length > kQuoted)
          out = out.substr(0, quote_start + kQuoted) + "...(" + std::to_string(length - kQuoted) + " more)";
        quote_start = std::string::npos;
      }
      out += '\'';
    } else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else out += static_cast<char>(c);
  }
  // An unclosed quote (or a long message without quotes): the whole line is bounded too.
  constexpr std::size_t kLine = 2000;
  if (out.size() > kLine) out = out.substr(0, kLine) + "...(" + std::to_string(out.size() - kLine) + " more)";
  return out;
}

bool names_stdout(int argc, char** argv) {
  struct stat out {};
  if (::fstat(1, &out) != 0) return false;
  for (int i = 2; i < argc; ++i) {
    struct stat st {};
    if (argv[i][0] != '-' && ::stat(argv[i], &st) == 0 && st.st_dev == out.st_dev && st.st_ino == out.st_ino) return true;
  }
  return false;
}

void progress_line(const std::string& command, const std::string& text) {
  // A line that begins with '\r' updates the one before: redrawn in place on a terminal, a
  // plain line elsewhere (a log keeps every tick).
  static const bool terminal = ::isatty(2) != 0;
  static bool open_line = false;  // a redrawn line is on the terminal, unfinished
  if (!text.empty() && text[0] == '\r') {
    if (terminal) {
      std::cerr << "\r\033[K[" << command << "] " << text.substr(1) << std::flush;
      open_line = true;
    } else {
      std::cerr << "[" << command << "] " << text.substr(1) << std::endl;
    }
    return;
  }
  if (open_line) std::cerr << "\n";
  open_line = false;
  std::cerr << "[" << command << "] " << text << std::endl;
}



}  // namespace hs::cli
