// `iksph sweep`: reading a sweep file and making its cases (sweep.hpp, docs/sweeps.md). The
// running of the cases and the table: sweep_run.cpp.
#include "sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <utility>

#include "scene.hpp"
#include "sweep_detail.hpp"

namespace iksph_app {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, const toml::node* n, const std::string& field,
                       const std::string& what, const std::string& allowed = "") {
  const int line = n ? std::max(1, static_cast<int>(n->source().begin.line)) : 1;
  std::string m = file.string() + ":" + std::to_string(line) + ": field '" + field + "': " + what;
  if (!allowed.empty()) m += "; allowed: " + allowed;
  throw scene_error(m);
}

/// The values of the `resolution` axis: integers in [4, 4000].
void check_resolutions(const fs::path& file, const std::string& field, const toml::array& a) {
  for (const auto& v : a)
    if (!v.is_integer() || *v.value<std::int64_t>() < 4 || *v.value<std::int64_t>() > 4000)
      fail(file, &v, field, "a resolution must be an integer in [4, 4000] particles along x",
           "integers, e.g. resolution = [100, 200, 300]");
}

bool usable_name(const std::string& s) {
  return !s.empty() && s.find_first_not_of('.') != std::string::npos &&
         s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.") ==
             std::string::npos;
}

/// The leaves of [grid] or [linked] (each a list of values) with their dotted paths, in file order.
void leaves(const fs::path& file, const std::string& table, const toml::table& t,
            const std::string& prefix,
            std::vector<std::pair<std::string, const toml::array*>>& out) {
  for (auto&& [k, v] : t) {
    const std::string path =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table())
      leaves(file, table, *sub, path, out);
    else if (const auto* a = v.as_array()) {
      if (a->empty())
        fail(file, &v, table + "." + path, "the list of values is empty", "a non-empty list");
      out.emplace_back(path, a);
    } else {
      fail(file, &v, table + "." + path, "expected a list of values, found a single value",
           "a list, e.g. " + path.substr(path.find('.') + 1) + " = [1.0, 2.0]");
    }
  }
}

void by_file_order(std::vector<std::pair<std::string, const toml::array*>>& v) {
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    const auto &sa = a.second->source().begin, &sb = b.second->source().begin;
    return sa.line != sb.line ? sa.line < sb.line : sa.column < sb.column;
  });
}

}  // namespace

namespace sweep_detail {

std::string resolve(toml::table& root, const std::string& path, slot& out) {
  std::vector<std::string> parts;
  for (std::size_t a = 0;;) {
    const std::size_t b = path.find('.', a);
    parts.push_back(path.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  toml::node* cur = &root;
  std::string here;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (p.empty()) return "an empty component in the path";
    const bool last = i + 1 == parts.size();
    std::size_t index = 0;
    if (auto* arr = cur->as_array()) {
      const auto r = std::from_chars(p.data(), p.data() + p.size(), index);
      if (r.ec != std::errc() || r.ptr != p.data() + p.size())
        return "'" + here + "' is a list: '" + p + "' is not an index (0, 1, ...)";
      if (index >= arr->size())
        return "index " + p + " is past the end of '" + here + "' (" + std::to_string(arr->size()) +
               " entries in the base scene)";
      if (last) {
        out = {cur, p, index};
        return "";
      }
      cur = arr->get(index);
    } else if (auto* tab = cur->as_table()) {
      if (last) {
        out = {cur, p, 0};
        return "";
      }
      cur = tab->get(p);
      if (!cur) return "the base scene has no '" + (here.empty() ? p : here + "." + p) + "'";
    } else {
      return "'" + here + "' is a single value in the base scene, not a table or a list";
    }
    here = here.empty() ? p : here + "." + p;
  }
  return "";
}

void assign(const slot& s, const toml::node& value) {
  value.visit([&](const auto& v) {
    if (auto* t = s.parent->as_table())
      t->insert_or_assign(s.key, v);
    else if (auto* a = s.parent->as_array())
      a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(s.index), v);
  });
}

std::string value_text(const toml::node& v) {
  if (const auto d = v.as_floating_point()) {
    char b[40];
    const auto r = std::to_chars(b, b + sizeof b, d->get());
    return std::string(b, r.ptr);
  }
  if (const auto i = v.as_integer()) return std::to_string(i->get());
  if (const auto s = v.as_string()) return s->get();
  if (const auto b = v.as_boolean()) return b->get() ? "true" : "false";
  std::ostringstream o;
  v.visit([&](const auto& x) { o << x; });
  return o.str();
}

std::vector<sweep_case> make_cases(const sweep_spec& spec) {
  const std::size_t n = spec.case_count();
  std::size_t width = 3;
  for (std::size_t m = n; m >= 1000; m /= 10) ++width;
  std::vector<sweep_case> cases(n);
  for (std::size_t c = 0; c < n; ++c) {
    sweep_case& k = cases[c];
    std::string num = std::to_string(c);
    k.name = "case_" + std::string(width - std::min(width, num.size()), '0') + num;
    k.index.resize(spec.axes.size());
    std::size_t rest = c;
    for (std::size_t a = spec.axes.size(); a-- > 0;) {
      k.index[a] = rest % spec.axes[a].size();
      rest /= spec.axes[a].size();
    }
    toml::table t = spec.base_table;
    std::ostringstream head;
    head << "# iksph sweep '" << spec.name << "' (" << spec.file.string() << "), " << k.name
         << ":\n# the base scene " << spec.base.string() << " with\n";
    for (std::size_t a = 0; a < spec.axes.size(); ++a)
      for (std::size_t f = 0; f < spec.axes[a].fields.size(); ++f) {
        const toml::node& v = *spec.axes[a].values[f].get(k.index[a]);
        if (spec.axes[a].fields[f] == "resolution") {  // checked by read_sweep: an integer
          k.resolution = static_cast<int>(v.value<std::int64_t>().value_or(0));
          continue;
        }
        slot s;
        (void)resolve(t, spec.axes[a].fields[f], s);  // checked by read_sweep
        assign(s, v);
        head << "#   " << spec.axes[a].fields[f] << " = " << value_text(v) << "\n";
      }
    if (!k.resolution) k.resolution = spec.resolution;
    if (k.resolution) head << "# run at --resolution " << *k.resolution << "\n";
    if (!t.contains("scene")) t.insert("scene", toml::table{});
    if (auto* sc = t["scene"].as_table()) sc->insert_or_assign("name", spec.name + "_" + k.name);
    std::ostringstream body;
    body << head.str() << "\n" << t << "\n";
    k.scene_text = body.str();
  }
  return cases;
}

}  // namespace sweep_detail

bool sweep_spec::resolution_axis() const {
  for (const auto& a : axes)
    for (const auto& f : a.fields)
      if (f == "resolution") return true;
  return false;
}

std::size_t sweep_spec::case_count() const {
  std::size_t n = axes.empty() ? 0 : 1;
  for (const auto& a : axes) n *= a.size();
  return n;
}

sweep_spec read_sweep(const fs::path& file) {
  sweep_spec s;
  s.file = file;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw scene_error(file.string() + ": cannot read the sweep file: " +
                      (fs::exists(file, ec) ? "not a regular file" : "no such file"));
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw scene_error(file.string() + ":" + std::to_string(e.source().begin.line) + ": " +
                      std::string(e.description()));
  }
  const std::string tables =
      "the tables [sweep] (base, name, resolution, directory, jobs), "
      "[grid] and [linked]";
  for (auto&& [k, v] : root)
    if (k != "sweep" && k != "grid" && k != "linked")
      fail(file, &v, std::string(k.str()), "unknown table or key", tables);
  const toml::table* sw = root["sweep"].as_table();
  if (!sw) fail(file, root.get("sweep"), "sweep", "a table [sweep] is required", tables);
  for (auto&& [k, v] : *sw)
    if (k != "base" && k != "name" && k != "resolution" && k != "directory" && k != "jobs")
      fail(file, &v, "sweep." + std::string(k.str()), "unknown key",
           "base, name, resolution, directory, jobs");

  const toml::node* base = sw->get("base");
  if (!base || !base->is_string())
    fail(file, base ? base : sw, "sweep.base",
         base ? "expected a string" : "the base scene is required",
         "the path of a scene file, relative to the sweep file");
  s.base = fs::absolute(file.parent_path() / base->as_string()->get()).lexically_normal();
  if (!fs::is_regular_file(s.base, ec))
    fail(file, base, "sweep.base",
         "cannot read the base scene " + s.base.string() + ": no such file",
         "the path of a scene file, relative to the sweep file");
  try {
    s.base_table = toml::parse_file(s.base.string());
  } catch (const toml::parse_error& e) {
    fail(file, base, "sweep.base",
         "cannot read the base scene " + s.base.string() + ":" +
             std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }

  s.name = file.stem().string();
  if (const toml::node* n = sw->get("name")) {
    if (!n->is_string()) fail(file, n, "sweep.name", "expected a string");
    s.name = n->as_string()->get();
  }
  if (!usable_name(s.name))
    fail(file, sw->get("name"), "sweep.name",
         "\"" + s.name + "\" is not a usable name (it names the results and the cases)",
         "a non-empty string of letters, digits, '-', '_', '.', not only dots");
  auto integer = [&](const char* key, std::int64_t lo, std::int64_t hi) -> std::optional<int> {
    const toml::node* n = sw->get(key);
    if (!n) return std::nullopt;
    const auto v = n->value<std::int64_t>();
    const std::string allowed =
        "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (!n->is_integer() || !v)
      fail(file, n, std::string("sweep.") + key, "expected an integer", allowed);
    if (*v < lo || *v > hi)
      fail(file, n, std::string("sweep.") + key, "value " + std::to_string(*v) + " is out of range",
           allowed);
    return static_cast<int>(*v);
  };
  s.resolution = integer("resolution", 4, 4000);
  s.jobs = integer("jobs", 1, 256).value_or(1);
  s.directory = fs::path("results") / s.name;
  if (const toml::node* n = sw->get("directory")) {
    if (!n->is_string() || n->as_string()->get().empty())
      fail(file, n, "sweep.directory", "expected a non-empty string", "a folder path");
    s.directory = n->as_string()->get();
  }

  std::set<std::string> seen;
  auto check_field = [&](const std::string& table, const std::string& field, const toml::array* a) {
    if (!seen.insert(field).second)
      fail(file, a, table + "." + field, "the field is varied twice", "each field once");
    if (field == "resolution") {
      check_resolutions(file, table + "." + field, *a);
      if (s.resolution)
        fail(file, a, table + "." + field,
             "the sweep varies the resolution and sets sweep.resolution", "one of the two");
      return;
    }
    sweep_detail::slot sl;
    if (const std::string why = sweep_detail::resolve(s.base_table, field, sl); !why.empty())
      fail(file, a, table + "." + field, why, "a dotted path into the base scene");
  };
  if (const toml::node* g = root.get("grid")) {
    if (!g->is_table()) fail(file, g, "grid", "expected a table [grid]");
    std::vector<std::pair<std::string, const toml::array*>> v;
    leaves(file, "grid", *g->as_table(), "", v);
    by_file_order(v);
    for (const auto& [field, a] : v) {
      check_field("grid", field, a);
      s.axes.push_back({{field}, {*a}});
    }
  }
  if (const toml::node* l = root.get("linked")) {
    if (!l->is_table()) fail(file, l, "linked", "expected a table [linked]");
    std::vector<std::pair<std::string, const toml::array*>> v;
    leaves(file, "linked", *l->as_table(), "", v);
    by_file_order(v);
    sweep_axis axis;
    for (const auto& [field, a] : v) {
      check_field("linked", field, a);
      if (!axis.values.empty() && a->size() != axis.size())
        fail(file, a, "linked." + field,
             "has " + std::to_string(a->size()) + " values, '" + axis.fields.front() + "' has " +
                 std::to_string(axis.size()),
             "lists of one length (the fields of [linked] vary together)");
      axis.fields.push_back(field);
      axis.values.push_back(*a);
    }
    if (!axis.fields.empty()) s.axes.push_back(std::move(axis));
  }
  if (s.axes.empty())
    fail(file, nullptr, "grid", "the sweep varies nothing",
         "a table [grid] or [linked] with at least one field = [values]");
  if (s.case_count() > 10000)
    fail(file, nullptr, "grid", std::to_string(s.case_count()) + " cases", "at most 10000 cases");
  return s;
}

}  // namespace iksph_app
