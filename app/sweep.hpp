// Parameter sweeps of the iksph app: `iksph sweep SWEEP.toml` (docs/sweeps.md).
//
// A sweep file names a base scene and the fields to vary, each a dotted path into the scene
// (`confining.sigma_x`, `fractures.2.angle`: array elements by their 0-based index) with its
// list of values; the field `resolution` (not a scene field) gives each case its own `--resolution`
// (the physical loading kept, as `iksph run --resolution`). [grid] varies its fields independently
// (every combination); [linked] varies its fields together (lists of one length: one axis). Each
// case is the base scene with the overrides, written to <dir>/scenes/<case>.toml and run as its own
// process (`iksph run`,
// `--jobs` at a time) into <dir>/<case>/; a case whose checkpoint is there is resumed, a finished
// one with an unchanged scene is kept. sweep.csv collects one row per case (the overrides, the
// status and error, the characteristic loads, the per-NF modes, the run time); sweep.json the
// axes; scripts/plot_sweep.py draws the charts.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace iksph_app {

/// One axis of a sweep: one field ([grid]) or several varied together ([linked]).
struct sweep_axis {
  std::vector<std::string> fields;  ///< dotted paths into the scene
  std::vector<toml::array> values;  ///< per field, the axis' values (all of one length)
  [[nodiscard]] std::size_t size() const { return values.empty() ? 0 : values.front().size(); }
};

/// A sweep file, read and checked against its base scene.
struct sweep_spec {
  std::filesystem::path file;       ///< the sweep file
  std::filesystem::path base;       ///< the base scene (absolute)
  toml::table base_table;           ///< its TOML
  std::string name;                 ///< [sweep] name (default: the file's stem)
  std::optional<int> resolution;    ///< particles along x for every case (`--resolution`)
  std::filesystem::path directory;  ///< results folder (default results/<name>)
  int jobs = 1;                     ///< cases run at a time
  std::vector<sweep_axis> axes;     ///< [grid] fields first (file order), then [linked]
  [[nodiscard]] std::size_t case_count() const;
  /// Whether an axis is `resolution` (each case its own `--resolution`: a convergence study).
  [[nodiscard]] bool resolution_axis() const;
};

/// Reads and validates a sweep file; every field path must resolve in the base scene. Throws
/// scene_error (file, line, field, allowed values).
sweep_spec read_sweep(const std::filesystem::path& file);

/// How `iksph sweep` runs.
struct sweep_options {
  std::filesystem::path executable;  ///< the iksph binary the cases run with
  bool plots = true;                 ///< draw the charts (scripts/plot_sweep.py)
};

/// Runs the sweep's cases and writes sweep.csv, sweep.json and the charts. Returns the exit
/// status: 0 every case ran, 2 one or more failed (each recorded in sweep.csv with its error).
int run_sweep(const sweep_spec& spec, const sweep_options& opt);

}  // namespace iksph_app
