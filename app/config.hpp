// What one of the app's pre-built configurations is (app_config); which ones are built:
// configurations.hpp (kernel x criterion x pair rule and contact, compile time). Viscosity,
// artificial stress and damping are run-time parameters of the policies.
#pragma once

#include <algorithm>
#include <filesystem>
#include <optional>
#include <type_traits>

#include "iksph/loading/cubic_law_loading.hpp"
#include "iksph/loading/two_phase_loading.hpp"
#include "iksph/loading/volume_control.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/stabilisation/gray_monaghan_swift.hpp"

#include "configurations.hpp"
#include "output.hpp"
#include "scene.hpp"

namespace iksph_app {

/// Gray-Monaghan-Swift artificial stress that a scene can switch off at run time
/// (method.artificial_stress = 0): then every term is exactly zero.
struct switchable_artificial_stress {
  using scalar_type = double;
  static constexpr int dimension = 2;
  static constexpr bool enabled = true;
  using tensor_type = iksph::tensor_t<double, 2>;

  switchable_artificial_stress() = default;
  /// epsilon >= 0 (0: off), exponent n in [1, 16], dx/h > 0.
  switchable_artificial_stress(double epsilon, int n, double dx_over_h)
      : gms_(epsilon, n, dx_over_h), on_(epsilon > 0) {}

  [[nodiscard]] tensor_type particle_term(const tensor_type& sigma, double rho) const {
    return on_ ? gms_.particle_term(sigma, rho) : tensor_type::Zero();
  }
  [[nodiscard]] double pair_factor(double w_ratio) const noexcept {
    return on_ ? gms_.pair_factor(w_ratio) : 0.0;
  }
  [[nodiscard]] double spacing(double h) const noexcept { return gms_.spacing(h); }
  /// Read by the stepper: when false its clean rows keep the sweep without artificial stress.
  [[nodiscard]] bool active() const noexcept { return on_; }

 private:
  iksph::gray_monaghan_swift<2> gms_{0.0, 4};
  bool on_ = false;
};

static_assert(iksph::ArtificialStress<switchable_artificial_stress>);

/// The fluid loading of the app's contact configurations: the paper's schedule
/// (two_phase_loading, `schedule`) or, with `[loading] control = "volume"`, the pump
/// (`volume`, loading/volume_control.hpp), chosen at run time. With the schedule the stepper
/// measures no network (`measures_network()` false) and every step is the schedule's.
struct switchable_fluid_loading : iksph::two_phase_loading<double> {
  iksph::volume_controlled_loading<double> volume;
  iksph::cubic_law_loading<double> flow;  ///< `[fluid] flow = "cubic_law"`
  bool volume_control = false;
  bool cubic_law = false;  ///< with volume_control: the flow model instead of instant flow
  static constexpr bool wants_topology = true;

  [[nodiscard]] bool measures_network() const noexcept { return volume_control; }
  [[nodiscard]] bool measures_topology() const noexcept { return volume_control && cubic_law; }
  void update(std::size_t n, double t) { iksph::two_phase_loading<double>::update(n, t); }
  void update(std::size_t n, double t, const iksph::fluid_network<double>& net) {
    if (!volume_control)
      iksph::two_phase_loading<double>::update(n, t);
    else if (cubic_law)
      flow.update(n, t, net);
    else
      volume.update(n, t, net);
  }
  [[nodiscard]] double pressure() const noexcept {
    if (!volume_control) return iksph::two_phase_loading<double>::pressure();
    return cubic_law ? flow.pressure() : volume.pressure();
  }
  template <class Vector>
  [[nodiscard]] double pressure_at(std::size_t j, const Vector& x) const noexcept {
    return volume_control && cubic_law ? flow.pressure_at(j, x) : pressure();
  }
  void validate() const {
    if (!volume_control)
      iksph::two_phase_loading<double>::validate();
    else if (cubic_law)
      flow.validate();
    else
      volume.validate();
  }
  template <class V>
  void fields(V& v) {
    iksph::two_phase_loading<double>::fields(v);
    volume.fields(v);
    flow.fields(v);
  }
  template <class V>
  void fields(V& v) const {
    iksph::two_phase_loading<double>::fields(v);
    volume.fields(v);
    flow.fields(v);
  }
  /// What pressure_history.csv and summary.json report of the pump (either model).
  [[nodiscard]] double injected_volume() const noexcept {
    return cubic_law ? flow.injected_volume() : volume.injected_volume();
  }
  [[nodiscard]] double network_volume() const noexcept {
    return cubic_law ? flow.network_volume() : volume.network_volume();
  }
  [[nodiscard]] double fluid_volume() const noexcept {
    return cubic_law ? flow.fluid_volume() : volume.fluid_volume();
  }
  /// The water particles the fluid fills: the cubic law's filled_particles(); instant flow:
  /// `water` while the network is full, else water times fluid / network volume.
  [[nodiscard]] double wet_particles(std::size_t water) const noexcept {
    if (cubic_law) return flow.filled_particles();
    const double v = volume.network_volume();
    return v > 0 ? double(water) * std::min(1.0, volume.fluid_volume() / v) : double(water);
  }
  [[nodiscard]] double bulk_modulus_used() const noexcept {
    return cubic_law ? flow.min_bulk_modulus() : volume.effective_bulk_modulus();
  }
  [[nodiscard]] const iksph::fluid_network<double>& network() const noexcept {
    return cubic_law ? flow.network() : volume.network();
  }
};
static_assert(iksph::NetworkFluidLoading<switchable_fluid_loading>);

/// 2P-IKSPH (presets::two_phase_iksph<2>) with one entry of each axis of the app's table
/// (configurations.hpp): the scene's kernel, criterion and pair rule with its contact model
/// (iksph::no_contact for the paper's entries: the type a Config without the slot gets, so their
/// results are those of the preset bit for bit; coulomb_contact: presets::hydrofrac's).
template <class KernelEntry, class CriterionEntry, class PairRuleEntry>
struct app_config : iksph::presets::two_phase_iksph<2> {
  using kernel = typename KernelEntry::type;
  using fracture = typename CriterionEntry::type;
  using pair_rule = typename PairRuleEntry::type;
  using contact = typename PairRuleEntry::contact_type;
  using artificial_stress = switchable_artificial_stress;
  /// The paper's loading; with contact also the pump (loading.control = "volume").
  using fluid_loading = std::conditional_t<contact::enabled, switchable_fluid_loading,
                                           iksph::two_phase_loading<double>>;
  /// The table's entries: how run_scene builds the criterion and the pair rule from the scene.
  using fracture_entry = CriterionEntry;
  using pair_rule_entry = PairRuleEntry;
};

/// How a run is driven from the command line.
struct run_options {
  std::filesystem::path output;  ///< results folder
  bool quiet = false;            ///< no progress bar
  bool check_only = false;       ///< build the particles and the stepper, then stop
  /// Continue the run in `output` from its last checkpoint (from the start when it has none).
  bool resume = false;
};

/// What a run (or a check) produced.
struct run_outcome {
  run_summary summary;
  std::filesystem::path directory;  ///< empty for a check
  bool diverged = false;
  /// A resumed run: the step of the checkpoint it continued from (nullopt: it started at 0).
  std::optional<std::size_t> resumed_from;
};

/// Builds the scene through `Config` and runs it (definition in run.hpp, instantiated once per
/// built configuration: `configuration<K>`, one generated translation unit each).
template <class Config>
run_outcome run_scene(const scene_spec& scene, const run_options& opt);

/// Picks the configuration of the scene's [method] and runs it. Throws scene_error when this
/// binary was built without that configuration (IKSPH_APP_ALL_CONFIGURATIONS=OFF).
run_outcome dispatch(const scene_spec& scene, const run_options& opt);

}  // namespace iksph_app
