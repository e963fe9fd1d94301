#include "meshing/description.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <muParser.h>
#include <toml++/toml.h>

#include "files/atomic_file.h"

namespace hs {

namespace {

// The position of an assignment operator (=, +=, -=, *=, /=) in a formula, or npos; the
// comparisons ==, !=, <=, >= are not assignments.
std::size_t assignment_at(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '=') continue;
    const char before = i > 0 ? text[i - 1] : ' ', after = i + 1 < text.size() ? text[i + 1] : ' ';
    if (after == '=') {
      ++i;  // "==": skip both
      continue;
    }
    if (before == '!' || before == '<' || before == '>') continue;
    return i > 0 && (before == '+' || before == '-' || before == '*' || before == '/') ? i - 1 : i;
  }
  return std::string::npos;
}

// One formula: an expression only. The parameters are constants to the parser; the only
// variables are `variables` (the axes), which live in a map whose addresses are stable. An
// assignment (muparser's '=' would change a parameter after its require had passed) and a
// comma list ("1,2", of which muparser keeps the last) are refused.
class Formula {
 public:
  Formula(const std::string& path, const std::string& key, const std::string& text,
          const std::map<std::string, double>& constants, std::map<std::string, double>& variables)
      : path_(path), key_(key), text_(text) {
    const std::size_t eq = assignment_at(text);
    if (eq != std::string::npos)
      throw FileError(path, key + ": '" + text + "': an assignment at position " + std::to_string(eq) +
                                " (a formula is an expression only; compare with ==)");
    try {
      for (const auto& [name, value] : constants) parser_.DefineConst(name, value);
      for (auto& [name, value] : variables) parser_.DefineVar(name, &value);
      parser_.SetExpr(text);
      parser_.Eval();  // parses now, so that every error is reported at load
    } catch (const mu::Parser::exception_type& e) {
      const std::string msg = e.GetMsg();
      throw FileError(path, key + ": '" + text + "': " + msg +
                                (msg.find("position") == std::string::npos ? " (at position " + std::to_string(e.GetPos()) + ")" : ""));
    }
    if (parser_.GetNumResults() != 1)
      throw FileError(path, key + ": '" + text + "': a list of " + std::to_string(parser_.GetNumResults()) +
                                " expressions (a formula is one expression)");
  }
  double eval() const {
    try {
      return parser_.Eval();
    } catch (const mu::Parser::exception_type& e) {
      throw FileError(path_, key_ + ": '" + text_ + "': " + e.GetMsg());
    }
  }

 private:
  std::string path_, key_, text_;
  mu::Parser parser_;
};

// phi from four formulas over the axis names and the parameters.
class DescribedImmersion final : public Immersion {
 public:
  DescribedImmersion(const std::string& path, const std::map<std::string, double>& params,
                     const std::vector<std::string>& axes, const std::vector<std::pair<std::string, std::string>>& comps)
      : params_(params) {
    for (const std::string& a : axes) variables_[a] = 0.0;
    for (const std::string& a : axes) axis_.push_back(&variables_.at(a));
    for (const auto& [key, text] : comps) comp_.push_back(std::make_unique<Formula>(path, key, text, params_, variables_));
  }
  glm::dvec4 eval(const glm::dvec3& p) const override {
    for (int k = 0; k < 3; ++k) *axis_[k] = p[k];
    return {comp_[0]->eval(), comp_[1]->eval(), comp_[2]->eval(), comp_[3]->eval()};
  }

 private:
  std::map<std::string, double> params_;
  mutable std::map<std::string, double> variables_;  // the axes
  std::vector<double*> axis_;
  std::vector<std::unique_ptr<Formula>> comp_;
};

// A description is a page of text; a megabyte is a mistake or an attack.
constexpr long kMaxDescriptionBytes = 1 << 20;

std::string where(const toml::source_region& r) {
  return "line " + std::to_string(r.begin.line) + ", column " + std::to_string(r.begin.column);
}

void only_keys(const std::string& path, const std::string& table, const toml::table& t, const std::set<std::string>& known) {
  for (const auto& [k, v] : t)
    if (!known.count(std::string(k.str())))
      throw FileError(path, (table.empty() ? "" : table + ".") + std::string(k.str()) + ": unknown key (" +
                                where(v.source()) + ")");
}

std::string required_string(const std::string& path, const std::string& key, const toml::node* n) {
  if (!n) throw FileError(path, key + ": missing");
  if (!n->is_string()) throw FileError(path, key + ": must be a string (" + where(n->source()) + ")");
  return std::string(**n->as_string());
}

// A number, or a formula of the parameters.
double number_or_formula(const std::string& path, const std::string& key, const toml::node& n,
                         const std::map<std::string, double>& params) {
  if (n.is_integer()) return double(**n.as_integer());
  if (n.is_floating_point()) return **n.as_floating_point();
  std::map<std::string, double> none;
  if (n.is_string()) return Formula(path, key, std::string(**n.as_string()), params, none).eval();
  throw FileError(path, key + ": must be a number or a formula (" + where(n.source()) + ")");
}

// The file's TOML, read only if it is a regular file of a sane size (a FIFO named *.toml would
// block for ever).
toml::table read_description(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw FileError(path, "not a regular file");
  if (st.st_size > kMaxDescriptionBytes)
    throw FileError(path, std::to_string(st.st_size) + " bytes: a description file is at most " +
                              std::to_string(kMaxDescriptionBytes) + " bytes");
  toml::table doc;
  try {
    doc = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw FileError(path, std::string(e.description()) + " (" + where(e.source()) + ")");
  }
  return doc;
}

// The declared parameters, then the overrides (only of declared ones).
std::map<std::string, double> read_parameters(const std::string& path, const toml::table& doc,
                                              const std::map<std::string, double>& overrides) {
  std::map<std::string, double> params;
  if (const toml::node* n = doc.get("parameters")) {
    if (!n->is_table()) throw FileError(path, "parameters: must be a table");
    for (const auto& [k, v] : *n->as_table()) {
      const std::string key = "parameters." + std::string(k.str());
      if (!v.is_number()) throw FileError(path, key + ": must be a number (" + where(v.source()) + ")");
      params[std::string(k.str())] = v.is_integer() ? double(**v.as_integer()) : **v.as_floating_point();
    }
  }
  for (const auto& [k, v] : overrides) {
    if (!params.count(k)) throw FileError(path, "--param " + k + ": the file declares no parameter '" + k + "'");
    if (!std::isfinite(v)) throw FileError(path, "--param " + k + ": must be finite");
    params[k] = v;
  }
  return params;
}

// Constraints, with the parameters as variables: each must hold (a finite non-zero value).
void check_requirements(const std::string& path, const toml::table& doc, const std::map<std::string, double>& params) {
  if (const toml::node* n = doc.get("require")) {
    if (!n->is_table()) throw FileError(path, "require: must be a table of \"condition\" = \"message\"");
    for (const auto& [k, v] : *n->as_table()) {
      const std::string cond(k.str()), key = "require.\"" + cond + "\"";
      if (!v.is_string()) throw FileError(path, key + ": the message must be a string");
      std::map<std::string, double> none;
      const double value = Formula(path, key, cond, params, none).eval();
      // True is a finite non-zero value: NaN (sqrt(-1) > 0) is not true.
      if (!(std::isfinite(value) && value != 0.0)) throw FileError(path, key + ": " + std::string(**v.as_string()));
    }
  }
}

// The three axes of P: names, ranges, face rules.
struct Axes {
  std::vector<std::string> names, faces;
  glm::dvec3 lo{0.0}, hi{0.0};
  FaceRule rules[3];
};

Axes read_axes(const std::string& path, const toml::table& doc, const std::map<std::string, double>& params) {
  const toml::node* axes_node = doc.get("axis");
  if (!axes_node || !axes_node->is_array_of_tables() || axes_node->as_array()->size() != 3)
    throw FileError(path, "axis: exactly three [[axis]] tables are needed, the coordinates of P in order");
  Axes x;
  std::vector<std::string>& names = x.names;
  std::vector<std::string>& faces = x.faces;
  glm::dvec3& lo = x.lo;
  glm::dvec3& hi = x.hi;
  for (std::size_t a = 0; a < 3; ++a) {
    const toml::table& t = *axes_node->as_array()->at(a).as_table();
    const std::string key = "axis[" + std::to_string(a) + "]";
    only_keys(path, key, t, {"name", "range", "faces"});
    names.push_back(required_string(path, key + ".name", t.get("name")));
    const toml::node* range = t.get("range");
    if (!range || !range->is_array() || range->as_array()->size() != 2)
      throw FileError(path, key + ".range: must be [low, high] (numbers or formulas)");
    lo[static_cast<int>(a)] = number_or_formula(path, key + ".range[0]", *range->as_array()->get(0), params);
    hi[static_cast<int>(a)] = number_or_formula(path, key + ".range[1]", *range->as_array()->get(1), params);
    if (!(std::isfinite(lo[a]) && std::isfinite(hi[a]) && lo[a] < hi[a]))
      throw FileError(path, key + ".range: empty or not finite (" + std::to_string(lo[a]) + " .. " +
                                std::to_string(hi[a]) + ")");
    faces.push_back(t.get("faces") ? required_string(path, key + ".faces", t.get("faces")) : "periodic");
  }
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (names[a] == names[b]) throw FileError(path, "axis[" + std::to_string(a) + "].name: '" + names[a] + "' twice");
  FaceRule* const rules = x.rules;
  for (int a = 0; a < 3; ++a) {
    const std::string key = "axis[" + std::to_string(a) + "].faces";
    if (faces[a] == "periodic") rules[a].kind = FaceRule::Periodic;
    else if (faces[a] == "free") rules[a].kind = FaceRule::Free;
    else if (faces[a].rfind("flip ", 0) == 0) {
      rules[a].kind = FaceRule::Flip;
      const std::string other = faces[a].substr(5);
      for (int b = 0; b < 3; ++b)
        if (names[b] == other) rules[a].flip_axis = b;
      if (rules[a].flip_axis < 0 || rules[a].flip_axis == a)
        throw FileError(path, key + ": '" + faces[a] + "': flip needs another axis's name");
    } else {
      throw FileError(path, key + ": '" + faces[a] + "': expected \"periodic\", \"free\" or \"flip <other axis>\"");
    }
  }
  // Two flipped pairs of faces (RP^2 x S^1's square: u's faces flip psi, psi's flip u or a
  // third axis) identify the box's edges with themselves reversed around the corners, which
  // the gluing of identified facets does not handle: named here, not left to fail later as
  // "too coarse".
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      if (rules[a].kind == FaceRule::Flip && rules[b].kind == FaceRule::Flip)
        throw FileError(path, "axis[" + std::to_string(a) + "].faces '" + faces[a] + "' and axis[" + std::to_string(b) +
                                  "].faces '" + faces[b] +
                                  "': two flipped pairs of faces (as in RP^2 x S^1) are not supported; one axis may "
                                  "flip, the others periodic or free");
  return x;
}

// The immersion's four formulas over the axes and parameters.
std::unique_ptr<DescribedImmersion> read_immersion(const std::string& path, const toml::table& doc,
                                                   const std::map<std::string, double>& params,
                                                   const std::vector<std::string>& names) {
  const toml::node* imm = doc.get("immersion");
  if (!imm || !imm->is_table()) throw FileError(path, "immersion: missing (x, y, z, w formulas)");
  only_keys(path, "immersion", *imm->as_table(), {"x", "y", "z", "w"});
  std::vector<std::pair<std::string, std::string>> comps;
  for (const char* c : {"x", "y", "z", "w"})
    comps.push_back({std::string("immersion.") + c,
                     required_string(path, std::string("immersion.") + c, imm->as_table()->get(c))});
  for (const auto& [k, v] : params)
    for (const std::string& n : names)
      if (k == n) throw FileError(path, "parameters." + k + ": is also the name of an axis");
  return std::make_unique<DescribedImmersion>(path, params, names, comps);
}

// phi must agree on identified points: every identified pair of a 7 x 7 grid on each pair of
// glued faces is sampled.
void check_identified_faces(const std::string& path, const Axes& axes, const DescribedImmersion& immersion) {
  const std::vector<std::string>& names = axes.names;
  const std::vector<std::string>& faces = axes.faces;
  const glm::dvec3& lo = axes.lo;
  const glm::dvec3& hi = axes.hi;
  const FaceRule* const rules = axes.rules;
  const DescribedImmersion* const phi = &immersion;
  for (int a = 0; a < 3; ++a) {
    if (rules[a].kind == FaceRule::Free) continue;
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (int i = 0; i <= 6; ++i)
      for (int j = 0; j <= 6; ++j) {
        glm::dvec3 p;
        p[a] = lo[a];
        p[u] = lo[u] + (hi[u] - lo[u]) * i / 6.0;
        p[v] = lo[v] + (hi[v] - lo[v]) * j / 6.0;
        glm::dvec3 q = p;
        q[a] = hi[a];
        if (rules[a].kind == FaceRule::Flip) q[rules[a].flip_axis] = lo[rules[a].flip_axis] + hi[rules[a].flip_axis] - p[rules[a].flip_axis];
        const glm::dvec4 x = phi->eval(p), y = phi->eval(q);
        for (int k = 0; k < 4; ++k)
          if (!std::isfinite(x[k]) || !std::isfinite(y[k]))
            throw FileError(path, "immersion: not finite at a point of the " + names[a] + " faces");
        const double gap = std::sqrt((x - y).x * (x - y).x + (x - y).y * (x - y).y + (x - y).z * (x - y).z +
                                     (x - y).w * (x - y).w);
        const double size = std::sqrt(x.x * x.x + x.y * x.y + x.z * x.z + x.w * x.w);
        if (gap > 1e-6 * (1.0 + size)) {
          std::ostringstream s;
          s << "immersion: phi differs on the identified " << names[a] << " faces (" << faces[a] << "): at ("
            << p.x << ", " << p.y << ", " << p.z << ") and its image (" << q.x << ", " << q.y << ", " << q.z
            << ") by " << gap;
          throw FileError(path, s.str());
        }
      }
  }
}

}  // namespace

Model load_model_description(const std::string& path, const std::map<std::string, double>& overrides) {
  const toml::table doc = read_description(path);
  only_keys(path, "", doc, {"name", "parameters", "axis", "immersion", "require"});
  Model m;
  m.name = required_string(path, "name", doc.get("name"));
  m.params = read_parameters(path, doc, overrides);
  check_requirements(path, doc, m.params);
  const Axes axes = read_axes(path, doc, m.params);
  m.domain = box_domain(axes.lo, axes.hi, axes.rules);
  std::unique_ptr<DescribedImmersion> phi = read_immersion(path, doc, m.params, axes.names);
  check_identified_faces(path, axes, *phi);
  m.phi = std::move(phi);
  return m;
}

std::vector<DescribedModel> list_model_descriptions(const std::string& folder) {
  std::error_code ec;
  std::vector<DescribedModel> out;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    std::error_code kind;
    if (e.path().extension() != ".toml" || !e.is_regular_file(kind)) continue;  // a FIFO would block
    DescribedModel d{e.path().string(), ""};
    try {
      d.name = load_model_description(d.file).name;
    } catch (const std::exception& x) {
      d.name = std::string("(does not load: ") + x.what() + ")";
    }
    out.push_back(d);
  }
  if (ec) throw FileError(folder, "cannot list the folder: " + ec.message());
  std::sort(out.begin(), out.end(), [](const DescribedModel& a, const DescribedModel& b) { return a.file < b.file; });
  return out;
}

std::string shipped_models_folder() { return HS_MODELS_DIR; }

}  // namespace hs
