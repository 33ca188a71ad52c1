// The iksph app's scene: every field of a scene file (docs/scene-format.md), read and validated.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace iksph_app {

/// A scene file that cannot be used: the message reads
/// "<file>:<line>: field '<table.key>': <what is wrong>; allowed: <range>".
class scene_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// [method] kernel, criterion and pair_rule: compile-time policies, each the index of an entry
/// of the app's table (configurations.hpp: the axes kernels, criteria, pair_rules), whose names
/// are the scene's allowed values; 0, the first entry, is the default.
enum class kernel_choice : std::size_t {};
enum class criterion_choice : std::size_t {};
enum class pair_rule_choice : std::size_t {};
/// [method] contact: what failed particles carry. none: the paper's stress-free frozen ghosts;
/// coulomb: iksph::coulomb_contact<2> (no tension, Coulomb friction on the crack plane;
/// docs/contact.md). With pair_rule it selects the entry of the pair-rule axis
/// (configurations.hpp, interaction_of), which decides the pairs the app is built with.
enum class contact_choice : std::size_t { none = 0, coulomb = 1 };
/// [[fractures]] model of a natural fracture (iksph::scene::natural_fracture_model).
enum class nf_model_choice { open_slot, weak_plane };
/// What the domain search marks of a fracture: the paper's search (every particle within
/// search_radius dx) or one particle across the line (scene::segment::row_spacing = dx).
enum class marking_choice { search, one_row };
/// Unit of the loading rate.
enum class rate_unit_choice { pascal_per_step, pascal_per_second };
/// Kind of a fracture: hydraulic ones hold water at set-up, natural ones are dry.
enum class fracture_kind { hydraulic, natural };
/// confining.initial_field.
enum class initial_field_choice { uniform, kirsch };

/// [[wells]] layout: carved out of the lattice, or body-fitted rings blended into it.
enum class well_layout_choice { lattice, rings };
/// confining.boundary_stress.
enum class boundary_stress_choice { far_field, kirsch };
/// How the fluid is driven: the paper's prescribed pressure, or a pump
/// (loading/volume_control.hpp).
enum class control_choice { pressure, volume };
/// `[fluid] flow`: one pressure in the whole network, or cubic-law flow between water particles.
enum class flow_choice { instant, cubic_law };

/// A 2D point, m.
using point = std::array<double, 2>;

/// A well: a circle of water particles, m.
struct well_spec {
  point centre{};
  double radius = 0;
  well_layout_choice layout = well_layout_choice::rings;  ///< default: rings
  int line = 0;  ///< line of the [[wells]] entry in the scene file
};

/// A straight fracture between two end points, m.
struct fracture_spec {
  fracture_kind kind = fracture_kind::natural;
  point from{}, to{};
  marking_choice marking = marking_choice::search;
  // Natural fractures only (scene::natural_fracture_properties; defaults the paper's open slot).
  nf_model_choice model = nf_model_choice::open_slot;
  double cohesion = 0;          ///< c_NF, Pa (weak plane)
  double friction = 0.6;        ///< mu_NF (a crack's with contact, or the weak plane's)
  double tensile_strength = 0;  ///< T_NF, Pa (weak plane)
  int line = 0;                 ///< line of the [[fractures]] entry in the scene file
};

/// One scene, in SI units, after validation (all defaults filled in). Step counts and the
/// Pa/step rate are those of `resolution`; `apply_resolution` rescales them.
struct scene_spec {
  std::filesystem::path file;  ///< the scene file it was read from
  // [scene]
  std::string name, description;
  std::string series;           ///< e.g. "A" (optional): groups runs into a chart
  std::string series_variable;  ///< label of the series' abscissa, e.g. "sigma_y (MPa)"
  double series_value = 0;      ///< this scene's abscissa value
  // [domain]
  point lower{-0.5, -0.5}, upper{0.5, 0.5};
  int resolution = 0;       ///< particles along x (dx = width / resolution)
  int file_resolution = 0;  ///< resolution written in the file
  int resolution_line = 1;  ///< its line in the file
  double smoothing = 1.3;   ///< h / dx
  // [material]
  double density = 2600, young = 0, poisson = 0;
  double cohesion = 0, friction_angle_deg = 0, tensile_strength = 0;
  double gruneisen = 0, hugoniot_b = 0, hugoniot_c = 0;
  // [method]
  kernel_choice kernel{};        ///< default: cubic_spline
  criterion_choice criterion{};  ///< default: mohr_coulomb
  /// The entry of the pair-rule axis: [method] pair_rule together with contact.
  pair_rule_choice pair_rule{};                   ///< default: paper, no contact
  contact_choice contact = contact_choice::none;  ///< [method] contact (pair_rule's entry has it)
  double residual_friction_angle_deg = 30;        ///< phi_r of cracks grown with contact, deg
  /// K_Ic of the crack tips, Pa m^0.5 (core/tip_pass.hpp; contact only); 0 = off (the criterion
  /// alone, as the paper).
  double tip_toughness = 0;
  /// [method] water_force = "balanced": moving ghosts' water force that leaves a uniform in-situ
  /// stress in equilibrium (iksph::water_force::balanced); false: "legacy" (the default).
  bool balanced_water_force = false;
  /// l_c, m: the criterion on the stress averaged over l_c (fracture/regularised.hpp); 0 =
  /// local (the paper). Physical: not rescaled by apply_resolution.
  double criterion_length = 0;
  /// Where a wall particle is judged: at its own position (false, the paper) or on its stress
  /// extrapolated half a spacing to the wall it faces (true: [method] criterion_at = "wall",
  /// fracture/surface_extrapolated.hpp). Not with criterion_length > 0.
  bool criterion_at_wall = false;
  double shield_radius = 0.45;  ///< h (shielded pair rule)
  double viscosity_alpha = 1, viscosity_beta = 1, viscosity_eta2 = 0.01;
  double artificial_stress = 0;  ///< epsilon; 0 = off
  int artificial_stress_exponent = 4;
  double damping = 0;  ///< 1/s
  double cfl = 0.3;
  double search_radius = 0.6;          ///< dx
  double discrimination_radius = 2.0;  ///< dx
  double skin = 0.3;                   ///< h
  // [confining]
  double sigma_x = 0, sigma_y = 0;  ///< Pa, compression positive
  bool initial_stress = true;
  /// The initial stress: the far field everywhere, or the Kirsch field around the (one) well.
  initial_field_choice initial_field = initial_field_choice::uniform;
  std::size_t ramp_steps = 0;
  /// The confining layer's boundary particles at rest ([confining] layer_velocity = "at_rest":
  /// energy conserving, clamped sides; boundary/stress_layer.hpp) instead of moving with their
  /// partners' local deformation ("extrapolated", the default and the paper scenes').
  bool layer_at_rest = false;
  /// What the confining layer holds: the far field, or the Kirsch field of the (one) well at
  /// the current water pressure.
  boundary_stress_choice boundary_stress = boundary_stress_choice::far_field;
  // [[wells]], [[fractures]]
  std::vector<well_spec> wells;
  std::vector<fracture_spec> fractures;
  // [loading]
  std::size_t balance_steps = 3000;
  double rate = 0;
  rate_unit_choice rate_unit = rate_unit_choice::pascal_per_step;
  double initial_pressure = 0, max_pressure = 1e12;
  control_choice control = control_choice::pressure;
  double injection_rate = 0;  ///< m^2/s, control = volume
  // [fluid] (control = volume)
  double fluid_bulk_modulus = 2.2e9;  ///< Pa
  double fluid_initial_volume = 0;    ///< m^2 the stepper does not measure (a notch)
  flow_choice fluid_flow = flow_choice::instant;
  double fluid_viscosity = 1e-3;     ///< Pa s (flow = cubic_law)
  double fluid_min_aperture = 1e-6;  ///< m, residual hydraulic aperture (flow = cubic_law)
  /// flow = cubic_law: links carry at least the aperture that fills a node within a step
  /// (cubic_law_loading::storage_lag_floor; docs/fluid.md)
  bool fluid_storage_lag_floor = false;
  // [run]
  std::size_t max_steps = 0;
  bool stop_at_nf_initiation = true;
  std::size_t steps_after_nf_initiation = 200;
  // [analysis] (iksph::mode_options of classify_modes; summary.json "modes")
  double min_crack_length = 5;  ///< dx
  /// Runaway: new failures per MPa of pressure rise above which the run stops ("runaway"),
  /// checked every history_every steps; 0: off (no check, no runaway in the modes).
  double runaway_rate = 0;
  // [output]
  std::string directory;  ///< empty: results/<name>
  std::size_t vtu_every = 0;
  std::size_t history_every = 100;
  bool vtu = true;
  bool particles_csv = true;
  /// Wall seconds between checkpoints (checkpoint.bin in the results folder; `iksph resume`);
  /// 0: none.
  double checkpoint_every = 600;

  [[nodiscard]] double width() const { return upper[0] - lower[0]; }
  [[nodiscard]] double height() const { return upper[1] - lower[1]; }
  [[nodiscard]] double dx() const { return width() / resolution; }
  /// N / N_file: the factor applied to every step count by apply_resolution.
  [[nodiscard]] double step_scale() const { return double(resolution) / file_resolution; }
};

/// Reads and validates a scene file. Throws scene_error (file, line, field, allowed range) on a
/// missing or unreadable file, a TOML syntax error, an unknown key, a wrong type, a value out of
/// range, or an inconsistent geometry.
scene_spec read_scene(const std::filesystem::path& file);

/// Runs the scene at `resolution` particles along x instead of the file's, keeping the physical
/// loading: every step count (balance, ramp, max, after NF initiation, output cadences) is
/// multiplied by N / N_file (the CFL step scales with dx) and a Pa/step rate by N_file / N
/// (a Pa/s rate is unchanged). Re-validates the geometry at the new spacing.
void apply_resolution(scene_spec& s, int resolution);

/// Checks the geometry at the scene's spacing (domain a whole number of dx, wells and fractures
/// inside the particle region, the ring region of each ring well inside it and clear of the
/// other ring wells, no fracture overlapping a well, no natural fracture touching water
/// at set-up). Throws scene_error. Called by read_scene and apply_resolution.
void validate_geometry(const scene_spec& s);

/// The warning of `iksph check` for method.criterion_length: empty when l_c = 0 or
/// 2 dx <= l_c <= 5 dx, else a message (0 < l_c < 2 dx: the average spans too few particles to
/// be resolved and initiation depends on dx again; l_c > 5 dx: the app has no hourglass control,
/// and an overstressed tip's zero-energy mode unloads the average).
std::string criterion_length_warning(const scene_spec& s);
/// The warning of `iksph check` for cubic-law flow from a ring well without
/// fluid.storage_lag_floor (empty when none).
std::string storage_lag_warning(const scene_spec& s);

/// Names used in files and messages (kernel, criterion, pair rule: the table's names).
const char* to_string(kernel_choice k);
const char* to_string(criterion_choice c);
const char* to_string(pair_rule_choice p);
const char* to_string(contact_choice c);
const char* to_string(nf_model_choice m);
const char* to_string(marking_choice m);
const char* to_string(rate_unit_choice u);
const char* to_string(fracture_kind k);
const char* to_string(well_layout_choice l);

}  // namespace iksph_app
