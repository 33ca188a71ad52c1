// Reading and validating a scene file with toml++ (field reference: docs/scene-format.md).
#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include <toml++/toml.h>

#include "iksph/scene/ring_well.hpp"

#include "configurations.hpp"

namespace iksph_app {
namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// An allowed interval of a number; open ends are excluded.
struct range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  const char* unit = "";

  [[nodiscard]] bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
  [[nodiscard]] std::string str() const {
    std::string r = "a finite number in ";
    r += lo_open ? "(" : "[";
    r += std::isinf(lo) ? "-inf" : format_number(lo);
    r += ", ";
    r += std::isinf(hi) ? "inf" : format_number(hi);
    r += hi_open ? ")" : "]";
    if (*unit) r += std::string(" ") + unit;
    return r;
  }
};

range closed(double lo, double hi, const char* unit) { return {lo, hi, false, false, unit}; }
range positive(const char* unit, double hi = std::numeric_limits<double>::infinity()) {
  return {0, hi, true, false, unit};
}
range non_negative(const char* unit, double hi = std::numeric_limits<double>::infinity()) {
  return {0, hi, false, false, unit};
}

/// Throws the app's one error format.
[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& field,
                       const std::string& what, const std::string& allowed) {
  std::string m =
      file.string() + ":" + std::to_string(std::max(line, 1)) + ": field '" + field + "': " + what;
  if (!allowed.empty()) m += "; allowed: " + allowed;
  throw scene_error(m);
}

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

/// Reads the keys of one table, each at most once, and rejects the keys nobody read.
class table_reader {
 public:
  table_reader(const std::filesystem::path& file, const toml::table* t, std::string prefix,
               int line)
      : file_(file), t_(t), prefix_(std::move(prefix)), line_(line) {}

  [[nodiscard]] bool present() const { return t_ != nullptr; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] std::string field(std::string_view key) const {
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
  }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

  /// The node of `key`, or nullptr; marks the key as known.
  const toml::node* node(std::string_view key) {
    known_.emplace_back(key);
    if (!t_) return nullptr;
    return t_->get(key);
  }

  [[noreturn]] void missing(std::string_view key, const std::string& allowed) const {
    fail(file_, line_, field(key), "missing (required)", allowed);
  }

  /// A number (integers accepted) in `r`; `def` when absent, required when def is empty.
  double number(std::string_view key, const range& r, std::optional<double> def = std::nullopt) {
    const toml::node* n = node(key);
    if (!n) {
      if (!def) missing(key, r.str());
      return *def;
    }
    return number_of(*n, field(key), r);
  }

  double number_of(const toml::node& n, const std::string& name, const range& r) const {
    double v = 0;
    if (const auto* i = n.as_integer())
      v = static_cast<double>(i->get());
    else if (const auto* f = n.as_floating_point())
      v = f->get();
    else
      fail(file_, line_of(n), name, "expected a number, found " + type_name(n), r.str());
    if (!r.contains(v))
      fail(file_, line_of(n), name, "value " + format_number(v) + " is out of range", r.str());
    return v;
  }

  /// An integer in [lo, hi].
  std::int64_t integer(std::string_view key, std::int64_t lo, std::int64_t hi, const char* unit,
                       std::optional<std::int64_t> def = std::nullopt) {
    const std::string allowed = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                "]" + (*unit ? std::string(" ") + unit : "");
    const toml::node* n = node(key);
    if (!n) {
      if (!def) missing(key, allowed);
      return *def;
    }
    const auto* i = n->as_integer();
    if (!i)
      fail(file_, line_of(*n), field(key), "expected an integer, found " + type_name(*n), allowed);
    const std::int64_t v = i->get();
    if (v < lo || v > hi)
      fail(file_, line_of(*n), field(key), "value " + std::to_string(v) + " is out of range",
           allowed);
    return v;
  }

  bool boolean(std::string_view key, bool def) {
    const toml::node* n = node(key);
    if (!n) return def;
    const auto* b = n->as_boolean();
    if (!b)
      fail(file_, line_of(*n), field(key), "expected a boolean, found " + type_name(*n),
           "true or false");
    return b->get();
  }

  std::string string(std::string_view key, std::optional<std::string> def,
                     const std::string& allowed = "a string") {
    const toml::node* n = node(key);
    if (!n) {
      if (!def) missing(key, allowed);
      return *def;
    }
    const auto* s = n->as_string();
    if (!s)
      fail(file_, line_of(*n), field(key), "expected a string, found " + type_name(*n), allowed);
    return s->get();
  }

  /// One of `choices` (a string).
  std::string choice(std::string_view key, const std::vector<std::string>& choices,
                     std::optional<std::string> def) {
    std::string allowed;
    for (const auto& c : choices) allowed += (allowed.empty() ? "\"" : ", \"") + c + "\"";
    const std::string v = string(key, def, allowed);
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
      const toml::node* n = t_ ? t_->get(key) : nullptr;
      fail(file_, n ? line_of(*n) : line_, field(key), "unknown value \"" + v + "\"", allowed);
    }
    return v;
  }

  /// One of the entries of `Axis` (configurations.hpp), by its name; the first is the default.
  template <class Choice, class Axis>
  Choice entry(std::string_view key) {
    const std::vector<std::string> names(Axis::names.begin(), Axis::names.end());
    const std::string v = choice(key, names, names.front());
    return Choice(
        static_cast<std::size_t>(std::find(names.begin(), names.end(), v) - names.begin()));
  }

  /// A 2D point [x, y], m, each coordinate finite.
  point pair(std::string_view key, std::optional<point> def = std::nullopt) {
    const std::string allowed = "an array of two finite numbers [x, y] in m";
    const toml::node* n = node(key);
    if (!n) {
      if (!def) missing(key, allowed);
      return *def;
    }
    const auto* a = n->as_array();
    if (!a)
      fail(file_, line_of(*n), field(key), "expected an array, found " + type_name(*n), allowed);
    if (a->size() != 2)
      fail(file_, line_of(*n), field(key), "expected 2 numbers, found " + std::to_string(a->size()),
           allowed);
    point p{};
    for (std::size_t k = 0; k < 2; ++k)
      p[k] = number_of(*a->get(k), field(key) + "[" + std::to_string(k) + "]", range{});
    return p;
  }

  /// Errors on the first key that was not read.
  void finish() const {
    if (!t_) return;
    for (auto&& [k, v] : *t_) {
      if (std::find(known_.begin(), known_.end(), k.str()) != known_.end()) continue;
      std::string allowed;
      for (const auto& s : known_) allowed += (allowed.empty() ? "" : ", ") + s;
      fail(file_, static_cast<int>(k.source().begin.line), field(k.str()), "unknown key",
           allowed.empty() ? "no keys" : allowed);
    }
  }

 private:
  std::filesystem::path file_;
  const toml::table* t_;
  std::string prefix_;
  int line_;
  std::vector<std::string> known_;
};

/// The table `key` of the root (or nullptr); a non-table is an error.
const toml::table* sub_table(const std::filesystem::path& file, const toml::table& root,
                             std::string_view key, bool required, const std::string& what) {
  const toml::node* n = root.get(key);
  if (!n) {
    if (required) fail(file, 1, std::string(key), "missing table [" + std::string(key) + "]", what);
    return nullptr;
  }
  const auto* t = n->as_table();
  if (!t)
    fail(file, line_of(*n), std::string(key), "expected a table, found " + type_name(*n), what);
  return t;
}

int table_line(const toml::table* t) { return t ? static_cast<int>(t->source().begin.line) : 1; }

double seg_point_distance(const point& a, const point& b, const point& p) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy));
}

double cross(const point& o, const point& a, const point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

double seg_seg_distance(const fracture_spec& s, const fracture_spec& q) {
  const double d1 = cross(s.from, s.to, q.from), d2 = cross(s.from, s.to, q.to);
  const double d3 = cross(q.from, q.to, s.from), d4 = cross(q.from, q.to, s.to);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return 0;
  return std::min({seg_point_distance(s.from, s.to, q.from), seg_point_distance(s.from, s.to, q.to),
                   seg_point_distance(q.from, q.to, s.from),
                   seg_point_distance(q.from, q.to, s.to)});
}

std::string fmt_point(const point& p) {
  return "[" + format_number(p[0]) + ", " + format_number(p[1]) + "]";
}

std::string read_text(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw scene_error(file.string() + ": cannot read the scene file: no such file");
  if (std::filesystem::is_directory(file, ec))
    throw scene_error(file.string() + ": cannot read the scene file: it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw scene_error(file.string() + ": cannot read the scene file: permission denied?");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find('\0') != std::string::npos)
    throw scene_error(file.string() +
                      ":1: not a TOML scene file: it holds binary data (NUL bytes)");
  return text;
}

}  // namespace

std::string criterion_length_warning(const scene_spec& s) {
  const double lc = s.criterion_length, dx = s.dx();
  if (lc > 5 * dx)
    return s.file.string() +
           ": field 'method.criterion_length': warning: l_c = " + format_number(lc) +
           " m is above 5 dx = " + format_number(5 * dx) +
           " m: the app runs without hourglass control, and at l_c = 10 dx a zero-energy mode "
           "at the overstressed tip unloads the average under slow loading (a slit initiated "
           "57% late; docs/validation.md, \"Regularised initiation\"): use l_c <= 5 dx, or a "
           "library configuration with randles_libersky and ganzenmueller_hourglass";
  if (!(lc > 0) || lc >= 2 * dx) return {};
  return s.file.string() +
         ": field 'method.criterion_length': warning: l_c = " + format_number(lc) +
         " m is below 2 dx = " + format_number(2 * dx) +
         " m: the average is not resolved and initiation depends on dx again (use 0 for the "
         "local criterion, or >= 2 dx)";
}

std::string storage_lag_warning(const scene_spec& s) {
  if (s.fluid_flow != flow_choice::cubic_law || s.fluid_storage_lag_floor) return {};
  for (const auto& w : s.wells)
    if (w.layout == well_layout_choice::rings)
      return s.file.string() +
             ": field 'fluid.storage_lag_floor': warning: cubic-law flow from a body-fitted well "
             "(wells.layout = \"rings\") without the storage lag floor: nodes at the residual "
             "aperture lag their faces and the flow makes energy (A1_pump at 100 x 100: kinetic "
             "energy 41.7% of the injection work, 3.7% with the floor; docs/fluid.md): set "
             "fluid.storage_lag_floor = true";
  return {};
}

const char* to_string(kernel_choice k) { return kernels::name(static_cast<std::size_t>(k)); }
const char* to_string(criterion_choice c) { return criteria::name(static_cast<std::size_t>(c)); }
const char* to_string(pair_rule_choice p) { return pair_rules::name(static_cast<std::size_t>(p)); }
const char* to_string(contact_choice c) { return contact_names.at(static_cast<std::size_t>(c)); }
const char* to_string(nf_model_choice m) {
  return m == nf_model_choice::weak_plane ? "weak_plane" : "open_slot";
}
const char* to_string(marking_choice m) {
  return m == marking_choice::one_row ? "one_row" : "search";
}
const char* to_string(rate_unit_choice u) {
  return u == rate_unit_choice::pascal_per_step ? "Pa/step" : "Pa/s";
}
const char* to_string(fracture_kind k) {
  return k == fracture_kind::hydraulic ? "hydraulic" : "natural";
}
const char* to_string(well_layout_choice l) {
  return l == well_layout_choice::lattice ? "lattice" : "rings";
}

namespace {
/// The outer radius of a ring well's ring region at spacing dx, m (iksph::scene::build_hfnf's).
double ring_region_radius(const well_spec& w, double dx) {
  return iksph::scene::ring_well<>{
      {},
      w.radius,
      dx,
      iksph::scene::ring_well<>::rings_for(w.radius, dx, iksph::scene::default_ring_extent)}
      .outer();
}
}  // namespace

scene_spec read_scene(const std::filesystem::path& file) {
  const std::string text = read_text(file);
  // toml++ 3.3 reaches __builtin_unreachable when it tests these code points for whitespace
  // (marzer/tomlplusplus#190, #295; fuzz/README.md finding 2): refuse them anywhere.
  for (std::size_t k = 0, line = 1; k < text.size(); ++k) {
    const auto b = static_cast<unsigned char>(text[k]);
    auto c = [&](std::size_t i) {
      return i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80;
    };
    auto u = [&](std::size_t i) {
      return static_cast<unsigned>(static_cast<unsigned char>(text[i]) & 0x3F);
    };
    unsigned cp = 0;
    if (b == '\n')
      ++line;
    else if (b >= 0xC2 && b <= 0xDF && c(k + 1))
      cp = ((b & 0x1Fu) << 6) | u(k + 1);
    else if (b >= 0xE0 && b <= 0xEF && c(k + 1) && c(k + 2))
      cp = ((b & 0x0Fu) << 12) | (u(k + 1) << 6) | u(k + 2);
    if ((cp >= 0xA1 && cp <= 0x499) || (cp >= 0x2C5E && cp <= 0x2FFF) ||
        (cp >= 0x3001 && cp <= 0x3057) || (cp >= 0xFB26 && cp <= 0xFEFE)) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "U+%04X", cp);
      throw scene_error(file.string() + ":" + std::to_string(line) + ": character " + hex +
                        " is not supported (toml++ 3.3 bug); allowed: ASCII, or characters "
                        "outside U+00A1..U+0499, U+2C5E..U+2FFF, U+3001..U+3057, U+FB26..U+FEFE");
    }
  }
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw scene_error(file.string() + ":" + std::to_string(e.source().begin.line) +
                      ": TOML syntax error: " + std::string(e.description()));
  }
  if (root.empty())
    throw scene_error(file.string() +
                      ":1: the scene file is empty; a scene needs at least the tables [domain], "
                      "[material], [confining], [loading] and [run]");
  scene_spec s;
  s.file = file;
  bool ramp_given = false;
  int initial_field_line = 1;
  int boundary_stress_line = 1;
  int contact_line = 1;
  const std::set<std::string> top = {"scene",     "domain", "material",  "method",
                                     "confining", "wells",  "fractures", "loading",
                                     "fluid",     "run",    "analysis",  "output"};
  for (auto&& [k, v] : root)
    if (!top.count(std::string(k.str())))
      fail(file, static_cast<int>(k.source().begin.line), std::string(k.str()), "unknown key",
           "the tables scene, domain, material, method, confining, loading, fluid, run, "
           "analysis, output and the arrays of tables wells, fractures");

  {  // [scene]
    const toml::table* t = sub_table(file, root, "scene", false, "a table [scene]");
    table_reader r(file, t, "scene", table_line(t));
    s.name = r.string("name", file.stem().string(), "a string of letters, digits, '-', '_', '.'");
    if (s.name.empty() || s.name.find_first_not_of('.') == std::string::npos ||
        s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRS"
                                 "TUVWXYZ0123456789-_.") != std::string::npos)
      fail(file, t && t->get("name") ? line_of(*t->get("name")) : 1, "scene.name",
           "\"" + s.name + "\" is not a usable name (it names the results folder)",
           "a non-empty string of letters, digits, '-', '_', '.', not only dots");
    s.description = r.string("description", "");
    s.series = r.string("series", "");
    s.series_variable = r.string("series_variable", "");
    s.series_value = r.number("series_value", range{}, 0.0);
    r.finish();
  }
  {  // [domain]
    const toml::table* t = sub_table(file, root, "domain", true, "a table [domain]");
    table_reader r(file, t, "domain", table_line(t));
    s.lower = r.pair("lower", point{-0.5, -0.5});
    s.upper = r.pair("upper", point{0.5, 0.5});
    s.file_resolution = s.resolution =
        static_cast<int>(r.integer("resolution", 4, 4000, "particles along x"));
    s.resolution_line = line_of(*t->get("resolution"));
    s.smoothing = r.number("smoothing", closed(1.0, 2.0, "(h/dx)"), 1.3);
    for (int d = 0; d < 2; ++d)
      if (!(s.upper[d] > s.lower[d]))
        fail(file, t->get("upper") ? line_of(*t->get("upper")) : r.line(), "domain.upper",
             "upper " + fmt_point(s.upper) + " must exceed lower " + fmt_point(s.lower) +
                 " in x and y (the domain has a negative or zero size)",
             "upper[d] > lower[d], m");
    r.finish();
  }
  {  // [material]
    const toml::table* t = sub_table(file, root, "material", true, "a table [material]");
    table_reader r(file, t, "material", table_line(t));
    s.density = r.number("density", positive("kg/m^3", 1e5), 2600.0);
    s.young = r.number("young", positive("Pa", 1e13));
    s.poisson = r.number("poisson", {-0.99, 0.49, false, false, ""});
    s.cohesion = r.number("cohesion", non_negative("Pa", 1e11));
    s.friction_angle_deg = r.number("friction_angle", {0, 90, false, true, "deg"});
    s.tensile_strength = r.number("tensile_strength", non_negative("Pa", 1e11));
    s.gruneisen = r.number("gruneisen", non_negative("", 10), 0.0);
    s.hugoniot_b = r.number("hugoniot_b", closed(-1e13, 1e13, "Pa"), 0.0);
    s.hugoniot_c = r.number("hugoniot_c", closed(-1e13, 1e13, "Pa"), 0.0);
    r.finish();
  }
  {  // [method]
    const toml::table* t = sub_table(file, root, "method", false, "a table [method]");
    table_reader r(file, t, "method", table_line(t));
    s.kernel = r.entry<kernel_choice, kernels>("kernel");
    s.criterion = r.entry<criterion_choice, criteria>("criterion");
    // pair_rule and contact select one entry of the pair-rule axis together (interaction_of).
    const std::string rule =
        r.choice("pair_rule", pair_rules::distinct_names(), std::string(pair_rules::name(0)));
    s.contact =
        r.choice("contact", std::vector<std::string>(contact_names.begin(), contact_names.end()),
                 std::string(contact_names[0])) == contact_names[1]
            ? contact_choice::coulomb
            : contact_choice::none;
    contact_line = t && t->get("contact") ? line_of(*t->get("contact")) : r.line();
    if (const auto e = interaction_of(rule, s.contact)) {
      s.pair_rule = *e;
    } else {
      std::string allowed;
      for (std::size_t c = 0; c < contact_names.size(); ++c) {
        std::string rules;
        for (const auto& n : pair_rules::distinct_names())
          if (interaction_of(n, contact_choice(c)))
            rules += (rules.empty() ? "" : ", ") + ("\"" + n + "\"");
        if (rules.empty()) continue;
        allowed += (allowed.empty() ? "" : "; ") + std::string("contact = \"") + contact_names[c] +
                   "\" with pair_rule = " + rules;
      }
      fail(file, contact_line, "method.contact",
           "contact = \"" + std::string(to_string(s.contact)) +
               "\" cannot be combined with method.pair_rule = \"" + rule +
               "\" (contact makes open cracks the moving-ghost rule's ghosts: "
               "presets::hydrofrac, docs/contact.md)",
           allowed);
    }
    const bool phi_given = t && t->contains("residual_friction_angle");
    s.residual_friction_angle_deg = r.number("residual_friction_angle", closed(0, 89, "deg"), 30.0);
    if (phi_given && s.contact == contact_choice::none)
      fail(file, line_of(*t->get("residual_friction_angle")), "method.residual_friction_angle",
           "the friction of cracks grown in the run needs a contact model, but method.contact = "
           "\"none\"",
           "a number in [0, 89] deg with method.contact = \"coulomb\"");
    const bool tip_given = t && t->contains("tip_toughness");
    s.tip_toughness = r.number("tip_toughness", non_negative("Pa m^0.5 (0 = off)", 1e9), 0.0);
    if (tip_given && s.tip_toughness > 0 && s.contact == contact_choice::none)
      fail(file, line_of(*t->get("tip_toughness")), "method.tip_toughness",
           "crack tips read their stress intensity from the contact model's face partners, but "
           "method.contact = \"none\"",
           "0 (off), or a number in (0, 1e9] Pa m^0.5 with method.contact = \"coulomb\"");
    s.balanced_water_force =
        r.choice("water_force", {"legacy", "balanced"}, "legacy") == "balanced";
    if (s.balanced_water_force && rule != "moving")
      fail(file, line_of(*t->get("water_force")), "method.water_force",
           "the balanced water force is the moving-ghost rule's, but method.pair_rule = \"" + rule +
               "\"",
           "\"legacy\", or \"balanced\" with method.pair_rule = \"moving\"");
    s.criterion_length =
        r.number("criterion_length", non_negative("m (0 = local, the paper)", 10), 0.0);
    s.criterion_at_wall = r.choice("criterion_at", {"particle", "wall"}, "particle") == "wall";
    if (s.criterion_at_wall && s.criterion_length > 0)
      fail(file, t && t->get("criterion_at") ? line_of(*t->get("criterion_at")) : r.line(),
           "method.criterion_at",
           "\"wall\" judges the local stress at the wall, but method.criterion_length = " +
               format_number(s.criterion_length) + " m asks for the stress averaged over l_c",
           "\"particle\" (any criterion_length) or \"wall\" with criterion_length = 0");
    s.shield_radius = r.number("shield_radius", {0, 2, true, true, "h"}, 0.45);
    s.viscosity_alpha = r.number("viscosity_alpha", non_negative("", 10), 1.0);
    s.viscosity_beta = r.number("viscosity_beta", non_negative("", 10), 1.0);
    s.viscosity_eta2 = r.number("viscosity_eta2", positive("", 1), 0.01);
    s.artificial_stress = r.number("artificial_stress", non_negative("", 1), 0.0);
    s.artificial_stress_exponent =
        static_cast<int>(r.integer("artificial_stress_exponent", 1, 16, "", 4));
    s.damping = r.number("damping", non_negative("1/s", 1e9), 0.0);
    s.cfl = r.number("cfl", {0, 1, true, false, ""}, 0.3);
    s.search_radius = r.number("search_radius", {0, 3, true, false, "dx"}, 0.6);
    s.discrimination_radius = r.number("discrimination_radius", {0, 3, true, false, "dx"}, 2.0);
    s.skin = r.number("skin", non_negative("h", 2), 0.3);
    r.finish();
    if (s.discrimination_radius > 2 * s.smoothing + s.skin * s.smoothing)
      fail(file,
           t && t->get("discrimination_radius") ? line_of(*t->get("discrimination_radius"))
                                                : r.line(),
           "method.discrimination_radius",
           "value " + format_number(s.discrimination_radius) +
               " dx exceeds the neighbour-list radius (2 + skin) h = " +
               format_number((2 + s.skin) * s.smoothing) + " dx",
           "(0, (2 + method.skin) * domain.smoothing] dx");
  }
  {  // [confining]
    const toml::table* t = sub_table(file, root, "confining", true, "a table [confining]");
    table_reader r(file, t, "confining", table_line(t));
    s.sigma_x = r.number("sigma_x", closed(-1e10, 1e10, "Pa (compression positive)"));
    s.sigma_y = r.number("sigma_y", closed(-1e10, 1e10, "Pa (compression positive)"));
    s.initial_stress = r.boolean("initial_stress", true);
    s.initial_field = r.choice("initial_field", {"uniform", "kirsch"}, "uniform") == "uniform"
                          ? initial_field_choice::uniform
                          : initial_field_choice::kirsch;
    initial_field_line =
        t && t->get("initial_field") ? line_of(*t->get("initial_field")) : r.line();
    if (s.initial_field == initial_field_choice::kirsch && !s.initial_stress)
      fail(file, initial_field_line, "confining.initial_field",
           "\"kirsch\" sets the initial stress, but confining.initial_stress = false",
           "\"uniform\" or \"kirsch\", the latter with initial_stress = true");
    s.boundary_stress =
        r.choice("boundary_stress", {"far_field", "kirsch"}, "far_field") == "far_field"
            ? boundary_stress_choice::far_field
            : boundary_stress_choice::kirsch;
    boundary_stress_line =
        t && t->get("boundary_stress") ? line_of(*t->get("boundary_stress")) : r.line();
    s.layer_at_rest =
        r.choice("layer_velocity", {"extrapolated", "at_rest"}, "extrapolated") == "at_rest";
    ramp_given = t && t->contains("ramp_steps");
    s.ramp_steps = static_cast<std::size_t>(r.integer("ramp_steps", 0, 100000000, "steps", 0));
    r.finish();
  }
  auto table_array = [&](std::string_view key, const char* what) {
    std::vector<const toml::table*> out;
    const toml::node* n = root.get(key);
    if (!n) return out;
    const auto* a = n->as_array();
    if (!a)
      fail(file, line_of(*n), std::string(key),
           "expected an array of tables ([[" + std::string(key) + "]]), found " + type_name(*n),
           what);
    for (std::size_t k = 0; k < a->size(); ++k) {
      const auto* t = a->get(k)->as_table();
      if (!t)
        fail(file, line_of(*a->get(k)), std::string(key) + "[" + std::to_string(k) + "]",
             "expected a table, found " + type_name(*a->get(k)), what);
      out.push_back(t);
    }
    return out;
  };
  {  // [[wells]]
    const auto ws = table_array("wells", "[[wells]] tables with centre and radius");
    for (std::size_t k = 0; k < ws.size(); ++k) {
      table_reader r(file, ws[k], "wells[" + std::to_string(k) + "]", table_line(ws[k]));
      well_spec w;
      w.line = r.line();
      w.centre = r.pair("centre");
      w.radius = r.number("radius", positive("m"));
      w.layout = r.choice("layout", {"lattice", "rings"}, "rings") == "lattice"
                     ? well_layout_choice::lattice
                     : well_layout_choice::rings;
      r.finish();
      s.wells.push_back(w);
    }
  }
  if (s.initial_field == initial_field_choice::kirsch && s.wells.size() != 1)
    fail(file, initial_field_line, "confining.initial_field",
         "\"kirsch\" needs exactly one well, the scene has " + std::to_string(s.wells.size()),
         "\"uniform\", or \"kirsch\" with one [[wells]] table");
  if (s.boundary_stress == boundary_stress_choice::kirsch && s.wells.size() != 1)
    fail(file, boundary_stress_line, "confining.boundary_stress",
         "\"kirsch\" needs exactly one well, the scene has " + std::to_string(s.wells.size()),
         "\"far_field\", or \"kirsch\" with one [[wells]] table");
  {  // [[fractures]]
    const auto fs = table_array("fractures", "[[fractures]] tables");
    for (std::size_t k = 0; k < fs.size(); ++k) {
      table_reader r(file, fs[k], "fractures[" + std::to_string(k) + "]", table_line(fs[k]));
      fracture_spec f;
      f.line = r.line();
      f.kind = r.choice("kind", {"hydraulic", "natural"}, std::nullopt) == "hydraulic"
                   ? fracture_kind::hydraulic
                   : fracture_kind::natural;
      const bool ends = fs[k]->contains("from") || fs[k]->contains("to");
      const bool centred =
          fs[k]->contains("centre") || fs[k]->contains("length") || fs[k]->contains("angle");
      if (ends && centred)
        fail(file, r.line(), r.field("from"),
             "give either the end points (from, to) or centre, length and angle, not both",
             "from = [x, y] and to = [x, y] (m), or centre = [x, y] (m), length (m), angle (deg)");
      if (!ends && !centred)
        r.missing("from",
                  "from = [x, y] and to = [x, y] (m), or centre, "
                  "length and angle");
      if (ends) {
        f.from = r.pair("from");
        f.to = r.pair("to");
      } else {
        const point c = r.pair("centre");
        const double len = r.number("length", positive("m"));
        const double ang =
            r.number("angle", closed(-360, 360, "deg")) * 3.14159265358979323846 / 180;
        f.from = {c[0] - 0.5 * len * std::cos(ang), c[1] - 0.5 * len * std::sin(ang)};
        f.to = {c[0] + 0.5 * len * std::cos(ang), c[1] + 0.5 * len * std::sin(ang)};
      }
      if (std::hypot(f.to[0] - f.from[0], f.to[1] - f.from[1]) <= 0)
        fail(file, r.line(), r.field("to"), "the fracture has zero length",
             "two distinct end points");
      f.marking = r.choice("marking", {"search", "one_row"}, "search") == "one_row"
                      ? marking_choice::one_row
                      : marking_choice::search;
      // A natural fracture's model (scene::natural_fracture_properties).
      auto key_line = [&](const char* key) {
        return fs[k]->get(key) ? line_of(*fs[k]->get(key)) : r.line();
      };
      if (f.kind == fracture_kind::hydraulic) {
        for (const char* key : {"model", "cohesion", "friction", "tensile_strength"})
          if (fs[k]->contains(key))
            fail(file, key_line(key), r.field(key),
                 "a hydraulic fracture holds water: it has no natural-fracture model",
                 "model, cohesion, friction and tensile_strength only with kind = \"natural\"");
      } else {
        f.model = r.choice("model", {"open_slot", "weak_plane"}, "open_slot") == "weak_plane"
                      ? nf_model_choice::weak_plane
                      : nf_model_choice::open_slot;
        if (f.model == nf_model_choice::weak_plane && s.contact != contact_choice::coulomb)
          fail(file, key_line("model"), r.field("model"),
               "\"weak_plane\" (intact rock with a weak plane) needs a contact model, but "
               "method.contact = \"none\"",
               "\"open_slot\", or \"weak_plane\" with method.contact = \"coulomb\"");
        f.cohesion = r.number("cohesion", non_negative("Pa", 1e11), 0.0);
        f.friction = r.number("friction", non_negative("(coefficient)", 10), 0.6);
        f.tensile_strength = r.number("tensile_strength", non_negative("Pa", 1e11), 0.0);
        for (const char* key : {"cohesion", "tensile_strength"})
          if (fs[k]->contains(key) && f.model != nf_model_choice::weak_plane)
            fail(file, key_line(key), r.field(key),
                 "an open slot has no strength (its particles fail at set-up)",
                 std::string(key) + " only with model = \"weak_plane\"");
        if (fs[k]->contains("friction") && s.contact != contact_choice::coulomb)
          fail(file, key_line("friction"), r.field("friction"),
               "without contact (method.contact = \"none\") the open slot is stress free and "
               "carries no friction",
               "friction with method.contact = \"coulomb\"");
      }
      r.finish();
      s.fractures.push_back(f);
    }
  }
  {  // [loading]
    const toml::table* t = sub_table(file, root, "loading", true, "a table [loading]");
    table_reader r(file, t, "loading", table_line(t));
    s.balance_steps =
        static_cast<std::size_t>(r.integer("balance_steps", 0, 100000000, "steps", 3000));
    s.control = r.choice("control", {"pressure", "volume"}, "pressure") == "volume"
                    ? control_choice::volume
                    : control_choice::pressure;
    const bool volume = s.control == control_choice::volume;
    auto only_with = [&](const char* key, const char* mode, const char* instead) {
      if (const toml::node* n = t->get(key))
        fail(file, line_of(*n), std::string("loading.") + key,
             std::string("a field of loading.control = \"") + mode + "\"", instead);
    };
    if (volume) {
      if (s.contact == contact_choice::none)
        fail(file, t->get("control") ? line_of(*t->get("control")) : r.line(), "loading.control",
             "\"volume\" measures the cracks' opening through the contact model, and "
             "method.contact is \"none\"",
             "method.contact = \"coulomb\" with control = \"volume\"");
      for (const char* key : {"rate", "rate_unit", "initial_pressure"})
        only_with(key, "pressure", "with control = \"volume\": injection_rate (m^2/s)");
      s.injection_rate = r.number("injection_rate", non_negative("m^2/s", 1e3));
    } else {
      only_with("injection_rate", "volume", "with control = \"pressure\": rate");
      s.rate_unit = r.choice("rate_unit", {"Pa/step", "Pa/s"}, "Pa/step") == "Pa/step"
                        ? rate_unit_choice::pascal_per_step
                        : rate_unit_choice::pascal_per_second;
      s.rate = r.number("rate", non_negative(to_string(s.rate_unit), 1e12));
    }
    s.initial_pressure = r.number("initial_pressure", non_negative("Pa", 1e10), 0.0);
    s.max_pressure = r.number("max_pressure", non_negative("Pa", 1e12), 1e12);
    if (s.max_pressure < s.initial_pressure)
      fail(file, t->get("max_pressure") ? line_of(*t->get("max_pressure")) : r.line(),
           "loading.max_pressure",
           "value " + format_number(s.max_pressure) +
               " is below loading.initial_pressure = " + format_number(s.initial_pressure),
           "[loading.initial_pressure, 1e12] Pa");
    r.finish();
    // Without an initial stress the confining stress is ramped over half the balance.
    if (!ramp_given && !s.initial_stress) s.ramp_steps = s.balance_steps / 2;
  }
  {  // [fluid]: the pumped fluid (loading.control = "volume")
    const toml::table* t = sub_table(file, root, "fluid", false, "a table [fluid]");
    if (t && s.control != control_choice::volume)
      fail(file, table_line(t), "fluid",
           "the fluid's properties are used only with loading.control = \"volume\"",
           "remove [fluid], or set loading.control = \"volume\"");
    table_reader r(file, t, "fluid", table_line(t));
    s.fluid_bulk_modulus = r.number("bulk_modulus", positive("Pa", 1e12), 2.2e9);
    s.fluid_initial_volume = r.number("initial_volume", non_negative("m^2", 1e3), 0.0);
    s.fluid_flow = r.choice("flow", {"instant", "cubic_law"}, "instant") == "cubic_law"
                       ? flow_choice::cubic_law
                       : flow_choice::instant;
    s.fluid_viscosity = r.number("viscosity", positive("Pa s", 1e6), 1e-3);
    s.fluid_min_aperture = r.number("min_aperture", positive("m", 1e-2), 1e-6);
    if (s.fluid_flow == flow_choice::cubic_law && s.fluid_initial_volume > 0)
      fail(file, t->get("initial_volume") ? line_of(*t->get("initial_volume")) : r.line(),
           "fluid.initial_volume",
           "a field of fluid.flow = \"instant\" (with cubic_law every node's volume is measured, "
           "at least fluid.min_aperture times its face)",
           "remove fluid.initial_volume, or set fluid.min_aperture");
    s.fluid_storage_lag_floor = r.boolean("storage_lag_floor", false);
    if (s.fluid_storage_lag_floor && s.fluid_flow != flow_choice::cubic_law)
      fail(file, line_of(*t->get("storage_lag_floor")), "fluid.storage_lag_floor",
           "a field of fluid.flow = \"cubic_law\" (instant flow has no links to floor)",
           "remove fluid.storage_lag_floor, or set fluid.flow = \"cubic_law\"");
    r.finish();
  }
  {  // [run]
    const toml::table* t = sub_table(file, root, "run", true, "a table [run]");
    table_reader r(file, t, "run", table_line(t));
    s.max_steps = static_cast<std::size_t>(r.integer("max_steps", 1, 1000000000, "steps"));
    s.stop_at_nf_initiation = r.boolean("stop_at_nf_initiation", true);
    s.steps_after_nf_initiation = static_cast<std::size_t>(
        r.integer("steps_after_nf_initiation", 0, 100000000, "steps", 200));
    r.finish();
  }
  {  // [analysis]
    const toml::table* t = sub_table(file, root, "analysis", false, "a table [analysis]");
    table_reader r(file, t, "analysis", table_line(t));
    s.min_crack_length = r.number("min_crack_length", closed(0, 1000, "dx"), 5.0);
    s.runaway_rate =
        r.number("runaway_rate", non_negative("new failures per MPa (0: off)", 1e9), 0.0);
    r.finish();
  }
  {  // [output]
    const toml::table* t = sub_table(file, root, "output", false, "a table [output]");
    table_reader r(file, t, "output", table_line(t));
    s.directory = r.string("directory", "", "a path (relative to the working directory)");
    s.vtu = r.boolean("vtu", true);
    s.vtu_every =
        static_cast<std::size_t>(r.integer("vtu_every", 0, 1000000000, "steps (0: final only)", 0));
    s.history_every =
        static_cast<std::size_t>(r.integer("history_every", 1, 1000000000, "steps", 100));
    s.particles_csv = r.boolean("particles_csv", true);
    s.checkpoint_every =
        r.number("checkpoint_every", closed(0, 1e7, "wall seconds (0: no checkpoints)"), 600.0);
    r.finish();
  }
  validate_geometry(s);
  return s;
}

void validate_geometry(const scene_spec& s) {
  const double dx = s.dx();
  const double cells_y = s.height() / dx;
  if (std::abs(std::round(cells_y) * dx - s.height()) > 1e-9 * s.height() ||
      std::round(cells_y) < 1)
    fail(s.file, s.resolution_line, "domain.resolution",
         "the height " + format_number(s.height()) + " m is " + format_number(cells_y) +
             " particle spacings (dx = width / resolution = " + format_number(dx) +
             " m), not a whole number",
         "a resolution that makes height / dx a whole number");
  // Particle sites lie at lower + (k + 1/2) dx: primitives must lie within them.
  const point lo{s.lower[0] + 0.5 * dx, s.lower[1] + 0.5 * dx};
  const point hi{s.upper[0] - 0.5 * dx, s.upper[1] - 0.5 * dx};
  const std::string region = "inside the particle region [" + format_number(lo[0]) + ", " +
                             format_number(hi[0]) + "] x [" + format_number(lo[1]) + ", " +
                             format_number(hi[1]) + "] m (the domain less dx/2)";
  auto inside = [&](const point& p, double margin) {
    return p[0] - margin >= lo[0] - 1e-12 && p[0] + margin <= hi[0] + 1e-12 &&
           p[1] - margin >= lo[1] - 1e-12 && p[1] + margin <= hi[1] + 1e-12;
  };
  for (std::size_t k = 0; k < s.wells.size(); ++k) {
    const auto& w = s.wells[k];
    const std::string f = "wells[" + std::to_string(k) + "]";
    if (!inside(w.centre, w.radius))
      fail(s.file, w.line, f + ".centre",
           "the well (centre " + fmt_point(w.centre) + ", radius " + format_number(w.radius) +
               " m) is not inside the domain",
           "a circle " + region);
    if (w.radius < 0.5 * dx)
      fail(s.file, w.line, f + ".radius",
           "value " + format_number(w.radius) + " m is below half the particle spacing (" +
               format_number(0.5 * dx) + " m): the well holds no particle",
           "[dx/2, ...) m at this resolution");
    if (w.layout != well_layout_choice::rings) continue;
    const double outer = ring_region_radius(w, dx);
    if (!inside(w.centre, outer))
      fail(s.file, w.line, f + ".layout",
           "the rings of the well (centre " + fmt_point(w.centre) + ") reach out to radius " +
               format_number(outer) + " m, outside the particle region",
           "\"lattice\", or \"rings\" with the ring region (about " +
               format_number(iksph::scene::default_ring_extent) + " well radii, at least " +
               "radius + 2 dx) " + region);
    for (std::size_t q = 0; q < k; ++q) {
      const auto& o = s.wells[q];
      if (o.layout != well_layout_choice::rings) continue;
      const double d = std::hypot(w.centre[0] - o.centre[0], w.centre[1] - o.centre[1]);
      if (d < outer + ring_region_radius(o, dx))
        fail(s.file, w.line, f + ".layout",
             "the rings of the well (out to radius " + format_number(outer) +
                 " m) overlap those of well " + std::to_string(q) + " (out to " +
                 format_number(ring_region_radius(o, dx)) + " m, centres " + format_number(d) +
                 " m apart)",
             "\"lattice\" for one of them, or ring wells whose ring regions (about " +
                 format_number(iksph::scene::default_ring_extent) + " well radii) do not overlap");
    }
  }
  const double search = s.search_radius * dx, disc = s.discrimination_radius * dx;
  for (std::size_t k = 0; k < s.fractures.size(); ++k) {
    const auto& fr = s.fractures[k];
    const std::string f = "fractures[" + std::to_string(k) + "]";
    if (!inside(fr.from, 0) || !inside(fr.to, 0))
      fail(s.file, fr.line, f + (inside(fr.from, 0) ? ".to" : ".from"),
           "the fracture from " + fmt_point(fr.from) + " to " + fmt_point(fr.to) +
               " leaves the domain",
           "end points " + region);
    for (std::size_t q = 0; q < s.wells.size(); ++q) {
      const auto& w = s.wells[q];
      const double d = seg_point_distance(fr.from, fr.to, w.centre);
      if (fr.kind == fracture_kind::hydraulic && d < w.radius * (1 - 1e-9))
        fail(s.file, fr.line, f,
             "the hydraulic fracture overlaps well " + std::to_string(q) +
                 ": it passes through the well (closest approach to the centre " +
                 format_number(d) + " m < radius " + format_number(w.radius) + " m)",
             "a hydraulic fracture that starts at or outside the well wall");
      const double clearance = w.radius + search + disc;
      if (fr.kind == fracture_kind::natural && d <= clearance)
        fail(s.file, fr.line, f,
             "the natural fracture overlaps or touches well " + std::to_string(q) +
                 " (closest approach to its centre " + format_number(d) +
                 " m): it would be flooded at set-up",
             "a closest approach above radius + (search_radius + discrimination_radius) dx = " +
                 format_number(clearance) + " m");
    }
  }
  for (std::size_t k = 0; k < s.fractures.size(); ++k)
    for (std::size_t q = 0; q < s.fractures.size(); ++q) {
      const auto &a = s.fractures[k], &b = s.fractures[q];
      if (a.kind != fracture_kind::natural || b.kind != fracture_kind::hydraulic) continue;
      const double d = seg_seg_distance(a, b), clearance = 2 * search + disc;
      if (d <= clearance)
        fail(s.file, a.line, "fractures[" + std::to_string(k) + "]",
             "the natural fracture touches hydraulic fracture " + std::to_string(q) +
                 " (distance " + format_number(d) + " m): it would be flooded at set-up",
             "a distance above (2 search_radius + discrimination_radius) dx = " +
                 format_number(clearance) + " m");
    }
}

void apply_resolution(scene_spec& s, int resolution) {
  if (resolution < 4 || resolution > 4000)
    throw scene_error("--resolution: value " + std::to_string(resolution) +
                      " is out of range; allowed: an integer in [4, 4000] particles along x");
  s.resolution = resolution;
  const double f = s.step_scale();
  auto scale = [f](std::size_t n, std::size_t min) {
    if (n == 0) return std::size_t(0);
    return std::max(min, static_cast<std::size_t>(std::llround(double(n) * f)));
  };
  s.balance_steps = scale(s.balance_steps, 1);
  s.ramp_steps = scale(s.ramp_steps, 1);
  s.max_steps = scale(s.max_steps, 1);
  s.steps_after_nf_initiation = scale(s.steps_after_nf_initiation, 1);
  s.vtu_every = scale(s.vtu_every, 1);
  s.history_every = scale(s.history_every, 1);
  if (s.rate_unit == rate_unit_choice::pascal_per_step) s.rate /= f;
  try {
    validate_geometry(s);
  } catch (const scene_error& e) {
    throw scene_error(std::string(e.what()) + " (at --resolution " + std::to_string(resolution) +
                      ")");
  }
}

}  // namespace iksph_app
