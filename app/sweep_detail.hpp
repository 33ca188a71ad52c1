// The pieces of `iksph sweep` shared by sweep.cpp (the file, the cases) and sweep_run.cpp (the
// processes, the table).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "sweep.hpp"

namespace iksph_app::sweep_detail {

/// Where a dotted path ends: the table or list that holds it and the key or index in it.
struct slot {
  toml::node* parent = nullptr;
  std::string key;
  std::size_t index = 0;
};

/// Finds `path` in `root` (list elements by their 0-based index; the last component of a table
/// may be new). Returns "" and sets `out`, or why the path does not resolve.
std::string resolve(toml::table& root, const std::string& path, slot& out);

/// Puts a copy of `value` at the slot.
void assign(const slot& s, const toml::node& value);

/// A value as the CSV and the case lines show it (numbers in their shortest exact form).
std::string value_text(const toml::node& v);

/// One case of a sweep: its name, its value index on each axis and its scene file's text.
struct sweep_case {
  std::string name;                ///< case_000, case_001, ...
  std::vector<std::size_t> index;  ///< per axis
  std::string scene_text;
  std::optional<int> resolution;  ///< `--resolution` of the case (an axis, or sweep.resolution)
};

/// The cases of the sweep in order (the first axis slowest), each scene the base scene with the
/// case's values, scene.name "<sweep name>_<case>", and a header comment naming the values.
std::vector<sweep_case> make_cases(const sweep_spec& spec);

}  // namespace iksph_app::sweep_detail
