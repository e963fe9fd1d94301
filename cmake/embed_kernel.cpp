// Build helper: embed_kernel MAIN.cl INCLUDE_DIR OUTPUT.cpp SIGNATURES.h HOST.cpp DEPFILE NAMESPACE
//
// From one OpenCL program it writes four files:
//  - OUTPUT.cpp, defining `const char* const hs::kernels::NAMESPACE::source`: the source of
//    MAIN with each #include "..." expanded once (from INCLUDE_DIR, else the including file's
//    folder) and #line directives, so a build log's line numbers point into the original files;
//  - SIGNATURES.h, one struct per __kernel of MAIN with its name and its parameter list as a
//    C++ function type over the shared host types (a __global const T* parameter becomes
//    `const T*`, a __global T* `T*`, a value its type); its arguments by name, `args<Var>`, an
//    aggregate of references with the kernel's parameter names in its order (a path's
//    variables are Var<T>), filled with designated initializers, so that leaving one out,
//    misspelling one or giving two in another order does not compile; and `run_on_host`, the
//    kernel compiled as C++ run over work-items 0 .. global - 1 in order;
//  - HOST.cpp, that C++ build: MAIN itself compiled with kernels/host_build/opencl_c.h, so the
//    sequential path runs the very kernels of the OpenCL path, one work-item after another
//    (host/engine/host_path.h);
//  - DEPFILE, naming every file the expansion read, so that CMake rebuilds when any included
//    header changes (no hand-kept list).
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::set<std::string> seen;
std::vector<std::string> read_files;

bool readable(const std::string& p) { return std::ifstream(p).good(); }

std::string folder(const std::string& p) {
  const auto k = p.find_last_of('/');
  return k == std::string::npos ? "." : p.substr(0, k);
}

void expand(const std::string& path, const std::string& name, const std::string& include_dir, std::ostream& out,
            std::vector<std::string>* top_includes) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  read_files.push_back(path);
  out << "#line 1 \"" << name << "\"\n";
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string key = "#include \"";
    if (line.rfind(key, 0) == 0) {
      const std::string inc = line.substr(key.size(), line.find('"', key.size()) - key.size());
      if (top_includes) top_includes->push_back(inc);
      std::string p = include_dir + "/" + inc;
      if (!readable(p)) p = folder(path) + "/" + inc;
      if (!seen.count(p)) {
        seen.insert(p);
        expand(p, inc, include_dir, out, nullptr);
        out << "#line " << n + 1 << " \"" << name << "\"\n";
      } else {
        out << "\n";
      }
      continue;
    }
    out << line << "\n";
  }
}

std::string strip_comments(const std::string& s) {
  std::string r;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 2, "/*") == 0) {
      const auto e = s.find("*/", i + 2);
      i = e == std::string::npos ? s.size() : e + 1;
      r += ' ';
    } else if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') ++i;
      r += '\n';
    } else {
      r += s[i];
    }
  }
  return r;
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> w;
  std::string cur;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      cur += c;
    } else {
      if (!cur.empty()) w.push_back(cur), cur.clear();
      if (c == '*') w.push_back("*");
    }
  }
  if (!cur.empty()) w.push_back(cur);
  return w;
}

// OpenCL C type -> the host type of kernels/common/portable.h (structs keep their name).
std::string host_type(const std::string& t) {
  static const std::map<std::string, std::string> m = {
      {"uint", "hs_uint"},      {"int", "hs_int"},       {"float", "float"},         {"uchar", "hs_uchar"},
      {"float4", "hs_float4"},  {"int4", "hs_int4"},     {"uint4", "hs_uint4"},      {"hs_uint", "hs_uint"},
      {"hs_int", "hs_int"},     {"hs_uchar", "hs_uchar"}, {"hs_float4", "hs_float4"}, {"hs_int4", "hs_int4"},
      {"hs_uint4", "hs_uint4"}, {"hs_plane", "hs_plane"}, {"hs_dp_tree", "hs_dp_tree"},
      {"hs_active", "hs_active"}, {"hs_ring_slot", "hs_ring_slot"}};
  const auto it = m.find(t);
  if (it == m.end()) throw std::runtime_error("kernel parameter type '" + t + "' has no host type in embed_kernel");
  return it->second;
}

struct Kernel {
  std::string name;
  std::vector<std::string> params;  // host types
  std::vector<std::string> names;   // parameter names
  std::vector<std::string> cl_types;  // the OpenCL C type, without qualifiers
  std::vector<int> kinds;           // 0 a value, 1 a const buffer, 2 a buffer written
};

std::vector<Kernel> kernels_of(const std::string& text) {
  const std::string src = strip_comments(text);
  std::vector<Kernel> out;
  std::size_t at = 0;
  while ((at = src.find("__kernel", at)) != std::string::npos) {
    const auto open = src.find('(', at), close = src.find(')', open);
    if (open == std::string::npos || close == std::string::npos) throw std::runtime_error("unterminated __kernel");
    const std::vector<std::string> head = words(src.substr(at, open - at));
    Kernel k;
    k.name = head.back();
    std::stringstream list(src.substr(open + 1, close - open - 1));
    std::string param;
    while (std::getline(list, param, ',')) {
      std::vector<std::string> w = words(param);
      bool global = false, constant = false, pointer = false;
      std::string type;
      for (std::size_t i = 0; i + 1 < w.size(); ++i) {
        if (w[i] == "__global" || w[i] == "global") global = true;
        else if (w[i] == "const") constant = true;
        else if (w[i] == "*") pointer = true;
        else type = w[i];
      }
      if (w.size() >= 2 && w[w.size() - 2] == "*") pointer = true;
      if (type.empty() || w.empty()) throw std::runtime_error("cannot read a parameter of kernel " + k.name);
      if (pointer && !global) throw std::runtime_error("kernel " + k.name + ": pointer parameters must be __global");
      std::string h = host_type(type);
      k.cl_types.push_back(h);
      k.kinds.push_back(pointer ? (constant ? 1 : 2) : 0);
      if (pointer) h = (constant ? "const " : "") + h + "*";
      k.params.push_back(h);
      k.names.push_back(w.back());
    }
    out.push_back(k);
    at = close;
  }
  return out;
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename to " + path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 8) {
    std::cerr << "usage: embed_kernel MAIN.cl INCLUDE_DIR OUTPUT.cpp SIGNATURES.h HOST.cpp DEPFILE NAMESPACE\n";
    return 2;
  }
  try {
    const std::string main_file = argv[1], include_dir = argv[2], output = argv[3], signatures = argv[4],
                      host_cpp = argv[5], depfile = argv[6], ns = argv[7];
    const std::string shown = main_file.substr(main_file.find_last_of('/') + 1);
    std::ostringstream src;
    std::vector<std::string> top_includes;
    expand(main_file, shown, include_dir, src, &top_includes);
    if (src.str().find(")hsKernel\"") != std::string::npos) throw std::runtime_error("delimiter in source");

    std::ifstream main_in(main_file);
    std::stringstream main_text;
    main_text << main_in.rdbuf();
    const std::vector<Kernel> kernels = kernels_of(main_text.str());

    std::ostringstream cpp;
    cpp << "// Generated from " << shown << " by cmake/embed_kernel.cpp; do not edit.\n"
        << "namespace hs::kernels::" << ns << " {\nextern const char* const source;\n"
        << "const char* const source = R\"hsKernel(" << src.str() << ")hsKernel\";\n}\n";

    std::ostringstream h;
    h << "// Generated from kernels/" << shown << " by cmake/embed_kernel.cpp; do not edit.\n"
      << "// The program's source and, per __kernel, its name, its parameter list over the host types,\n"
      << "// its arguments by name (args<Var>) and its C++ build (run_on_host): the one definition of\n"
      << "// each step that every path launches (host/engine/cl_path.h, host/engine/host_path.h).\n"
      << "#pragma once\n\n#include <cstddef>\n#include <tuple>\n\n";
    for (const auto& inc : top_includes) h << "#include \"" << inc << "\"\n";
    h << "\nnamespace hs::kernels::" << ns << " {\n\nextern const char* const source;\n";
    for (const Kernel& k : kernels) {
      h << "\n// " << k.name << "(";
      for (std::size_t i = 0; i < k.names.size(); ++i) h << (i ? ", " : "") << k.names[i];
      h << ")\nstruct " << k.name << " {\n  static constexpr const char* name = \"" << k.name
        << "\";\n  static constexpr const char* program = \"kernels/" << shown << "\";\n"
        << "  static const char* program_source() { return source; }\n  using signature = void(";
      for (std::size_t i = 0; i < k.params.size(); ++i) h << (i ? ", " : "") << k.params[i];
      h << ");\n  template <template <class> class Var>\n  struct args {\n";
      for (std::size_t i = 0; i < k.params.size(); ++i) {
        const std::string& t = k.cl_types[i];
        h << "    " << (k.kinds[i] == 0 ? "const " + t + "&" : k.kinds[i] == 1 ? "const Var<" + t + ">&" : "Var<" + t + ">&")
          << " " << k.names[i] << ";\n";
      }
      h << "    auto tie() const { return std::forward_as_tuple(";
      for (std::size_t i = 0; i < k.names.size(); ++i) h << (i ? ", " : "") << k.names[i];
      h << "); }\n  };\n  static void run_on_host(std::size_t global";
      for (std::size_t i = 0; i < k.params.size(); ++i) h << ", " << k.params[i] << " " << k.names[i];
      h << ");\n};\n";
    }
    h << "\n}  // namespace hs::kernels::" << ns << "\n";

    std::ostringstream host;
    host << "// Generated from kernels/" << shown << " by cmake/embed_kernel.cpp; do not edit.\n"
         << "// The program compiled as C++: each kernel's run_on_host runs its work-items in order.\n"
         << "#include \"kernels/" << ns << "_signatures.h\"\n\n"
         << "namespace hs::kernels::" << ns << "::work_item {\n#include \"host_build/opencl_c.h\"\n"
         << "#include \"" << shown << "\"\n}  // namespace hs::kernels::" << ns << "::work_item\n\n"
         << "namespace hs::kernels::" << ns << " {\n";
    for (const Kernel& k : kernels) {
      host << "\nvoid " << k.name << "::run_on_host(std::size_t global";
      for (std::size_t i = 0; i < k.params.size(); ++i) host << ", " << k.params[i] << " " << k.names[i];
      host << ") {\n  for (std::size_t g = 0; g < global; ++g) {\n    work_item::hs_global_id = g;\n    work_item::"
           << k.name << "(";
      for (std::size_t i = 0; i < k.names.size(); ++i) host << (i ? ", " : "") << k.names[i];
      host << ");\n  }\n}\n";
    }
    host << "\n}  // namespace hs::kernels::" << ns << "\n";

    std::ostringstream dep;
    dep << output << ":";
    for (const auto& f : read_files) dep << " \\\n  " << f;
    dep << "\n";

    write_atomically(output, cpp.str());
    write_atomically(signatures, h.str());
    write_atomically(host_cpp, host.str());
    write_atomically(depfile, dep.str());
  } catch (const std::exception& e) {
    std::cerr << "embed_kernel: " << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
