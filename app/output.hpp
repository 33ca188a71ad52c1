// What a run of the iksph app writes (every file atomically) and how it reports progress.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "iksph/analysis/characteristic_loads.hpp"
#include "iksph/analysis/modes.hpp"
#include "iksph/base/state.hpp"

#include "scene.hpp"
#include "vtu.hpp"

namespace iksph_app {

/// The real particles at one step, in plain arrays (SI units, tension-positive stress).
struct particle_frame {
  std::size_t step = 0;
  double time = 0;            ///< s
  double water_pressure = 0;  ///< p_l, Pa
  std::vector<double> x, y, vx, vy;
  std::vector<double> sxx, sxy, syy, szz;  ///< total stress, Pa
  std::vector<double> p;                   ///< EOS pressure, Pa (compression positive)
  std::vector<std::uint8_t> state;         ///< 0 intact, 1 damaged, 2 water
  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
};

/// One row of the pressure history.
struct history_row {
  std::size_t step = 0;
  double time = 0, water_pressure = 0, kinetic_energy = 0;
  std::size_t damaged = 0, water = 0, events = 0;
  /// loading.control = "volume": pumped, network and fluid volumes (m^2), the fluid's K used.
  double injected = 0, network = 0, fluid = 0, bulk_modulus = 0;
  double wet = 0;  ///< the water particles the fluid fills (see switchable_fluid_loading)
};

/// loading.control = "volume": the fluid balance at the end (summary.json "fluid").
struct fluid_summary {
  bool volume_control = false;
  double injected = 0, network = 0, fluid = 0, cavity = 0, opening = 0;  ///< m^2
  double initial_fluid = 0;  ///< m^2 at p = 0 when the pump started
  double bulk_modulus = 0;   ///< Pa, the K of the last step
  std::size_t segments = 0;
  bool cubic_law = false;         ///< fluid.flow = "cubic_law"
  double mass_balance_error = 0;  ///< |V_injected - content gained| / V_injected (cubic law)
  std::size_t part_filled = 0;    ///< nodes dry at p = 0 at the end (cubic law)
  double remapped = 0;  ///< m^2 moved by the remap of nodes whose members changed (cubic law)
  bool storage_lag_floor = false;  ///< cubic_law_loading::storage_lag_floor (cubic law)
};

using event_type = iksph::fracture_event<double, 2>;
using report_type = iksph::interaction_report<double>;
using mode_report_type = iksph::mode_report<double>;

/// What the run summary (summary.json and the closing line) reports.
struct run_summary {
  std::size_t particles = 0, boundary_particles = 0, steps = 0, events = 0;
  double seconds = 0, simulated_time = 0, final_pressure = 0;
  int threads = 1;          ///< OpenMP threads of the run
  double cpu_seconds = 0;   ///< processor time of the run, all threads
  std::string stop_reason;  ///< max_steps, nf_initiation, runaway or diverged
  report_type report;       ///< analyse_interaction (summary.json "interaction_modes")
  /// classify_modes at the end of the run (summary.json "modes"), with its thresholds and the
  /// faces of each natural fracture (measure_nf_faces) it read dilation and slip from.
  mode_report_type modes;
  iksph::mode_options<double> mode_options;
  std::vector<iksph::nf_face_measure<double>> faces;
  fluid_summary fluid;
};

/// The names of the files a run writes into its results folder.
namespace files {
inline constexpr const char* pvd = "particles.pvd";
inline constexpr const char* history = "pressure_history.csv";
inline constexpr const char* events = "events.csv";
inline constexpr const char* loads = "characteristic_loads.csv";
inline constexpr const char* summary = "summary.json";
inline constexpr const char* particles_csv = "particles_final.csv";
}  // namespace files

/// Writes a run's results into one folder; each file goes to a temporary name first, then is
/// renamed, so a reader never sees half a file.
class run_writer {
 public:
  /// Creates `dir` (and parents). Throws std::runtime_error naming the path on failure.
  run_writer(const scene_spec& scene, std::filesystem::path dir);

  /// VTU of the frame (particles_<step>.vtu) and the updated PVD series.
  void write_frame(const particle_frame& f);
  /// particles_final.csv: x, y, state, max principal stress, pressure of the frame.
  void write_particles_csv(const particle_frame& f) const;
  void write_history(const std::vector<history_row>& rows) const;
  void write_events(const std::vector<event_type>& events) const;
  void write_loads(const report_type& r) const;
  void write_summary(const run_summary& r) const;
  [[nodiscard]] const std::filesystem::path& directory() const noexcept { return dir_; }
  /// The PVD series written so far; `restore_frames` puts back a resumed run's and rewrites it.
  [[nodiscard]] const std::vector<std::pair<double, std::string>>& frames() const noexcept {
    return pvd_.entries();
  }
  void restore_frames(std::vector<std::pair<double, std::string>> frames);

 private:
  const scene_spec& scene_;
  std::filesystem::path dir_;
  vtu::collection pvd_;
};

/// The maximum principal stress s1 (Pa, tension positive) with sigma_zz (plane strain).
double max_principal(double sxx, double sxy, double syy, double szz);

/// A progress bar with ETA on a terminal (redrawn in place, at most 5 times a second), plain
/// lines every 10% (or minute) when stderr is not a terminal or CI is set, nothing when quiet.
class progress {
 public:
  /// `eta_is_bound`: the run may stop early (e.g. at NF initiation): the ETA reads "<=".
  progress(std::string label, std::size_t total_steps, bool quiet, bool eta_is_bound);
  /// Reports step `step` of the total at water pressure p_l (Pa) with `events` so far.
  void update(std::size_t step, double water_pressure, std::size_t events);
  /// Ends the bar: a last report of the final step (not throttled), then a newline on a terminal.
  void finish(std::size_t step, double water_pressure, std::size_t events);

 private:
  std::string label_;
  std::size_t total_;
  bool quiet_, tty_;
  const char* eta_word_;
  std::chrono::steady_clock::time_point start_, last_;
  int last_decile_ = -1;
  bool drawn_ = false, force_ = false;
};

/// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace iksph_app
