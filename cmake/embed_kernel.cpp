// Build helper: embed_kernel MAIN.cl INCLUDE_DIR OUTPUT.cpp SYMBOL
//
// Writes OUTPUT.cpp defining `extern const char* const SYMBOL`: the OpenCL source of MAIN with
// each #include "..." expanded once (from the including file's folder, else INCLUDE_DIR), and
// #line directives so that a build log's line numbers point into the original files.
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

namespace {

std::set<std::string> seen;

bool readable(const std::string& p) { return std::ifstream(p).good(); }

std::string folder(const std::string& p) {
  const auto k = p.find_last_of('/');
  return k == std::string::npos ? "." : p.substr(0, k);
}

void expand(const std::string& path, const std::string& name, const std::string& include_dir, std::ostream& out) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  out << "#line 1 \"" << name << "\"\n";
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string key = "#include \"";
    if (line.rfind(key, 0) == 0) {
      const std::string inc = line.substr(key.size(), line.find('"', key.size()) - key.size());
      std::string p = folder(path) + "/" + inc, shown = inc;
      if (!readable(p)) p = include_dir + "/" + inc;
      if (!seen.count(p)) {
        seen.insert(p);
        expand(p, shown, include_dir, out);
        out << "#line " << n + 1 << " \"" << name << "\"\n";
      } else {
        out << "\n";
      }
      continue;
    }
    out << line << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: embed_kernel MAIN.cl INCLUDE_DIR OUTPUT.cpp SYMBOL\n";
    return 2;
  }
  try {
    std::ostringstream src;
    const std::string main_file = argv[1];
    expand(main_file, main_file.substr(main_file.find_last_of('/') + 1), argv[2], src);
    if (src.str().find(")hsKernel\"") != std::string::npos) throw std::runtime_error("delimiter in source");
    const std::string tmp = std::string(argv[3]) + ".tmp";
    {
      std::ofstream out(tmp);
      out << "// Generated from " << argv[1] << " by cmake/embed_kernel.cpp; do not edit.\n"
          << "extern const char* const " << argv[4] << ";\n"
          << "const char* const " << argv[4] << " = R\"hsKernel(" << src.str() << ")hsKernel\";\n";
      if (!out) throw std::runtime_error("cannot write " + tmp);
    }
    if (std::rename(tmp.c_str(), argv[3]) != 0) throw std::runtime_error(std::string("cannot rename to ") + argv[3]);
  } catch (const std::exception& e) {
    std::cerr << "embed_kernel: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
