// Validation case: breakdown of a well without pre-made fractures (../shared/VALIDATION.md
// Sect. 2). Closed forms (Hubbert-Willis; any criterion with a failure margin, e.g. Mohr-Coulomb,
// solved on the Kirsch field of a pressurised hole, at the wall or at the first particle row) and
// the SPH runner (water-filled well, pressure ramped by the 2P-IKSPH loading).
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "iksph/analytic/kirsch.hpp"
#include "iksph/base/material.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/base/principal.hpp"
#include "iksph/base/state.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/fracture/surface_extrapolated.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/scene/ring_well.hpp"

namespace iksph::cases {

// ---- closed forms -------------------------------------------------------------------------------

/// In-situ stress around the well, COMPRESSION POSITIVE magnitudes, Pa: far field `sxx` along x,
/// `syy` along y, and the out-of-plane in-situ stress `szz`. NaN (the default) for `szz` means the
/// plane-strain value nu (sxx + syy) of a plate compressed in its plane at eps_zz = 0, which is
/// what the SPH runner sets up.
struct borehole_stress {
  double sxx = 0, syy = 0;
  double poisson = 0.14;  ///< Poisson's ratio nu (for sigma_zz of plane strain)
  double szz = std::numeric_limits<double>::quiet_NaN();

  [[nodiscard]] double in_situ_zz() const { return std::isnan(szz) ? poisson * (sxx + syy) : szz; }
};

/// Hubbert-Willis breakdown pressure P_b = 3 S_min - S_max + sigma_t (Pa; compression-positive
/// far field S_max >= S_min, tensile strength sigma_t; impermeable wall, tensile failure at r = a).
[[nodiscard]] constexpr double hubbert_willis(double smax, double smin, double sigma_t) noexcept {
  return 3 * smin - smax + sigma_t;
}

/// Closed-form Mohr-Coulomb breakdown at the wall (r = a) on the S_max axis, Pa: the smaller of
/// the tensile branch (Hubbert-Willis, s1 = hoop stress P - (3 S_min - S_max) reaches sigma_t) and
/// the shear branch with s1 = hoop and s3 = radial = -P:
///   P_s = c cos(phi) + (3 S_min - S_max)(1 + sin(phi)) / 2.
/// Valid while the hoop stress is the largest and the radial the smallest principal stress at P_b
/// (sigma_zz = -nu (3 S_min - S_max) in between), which holds for the paper's rock and moderate
/// stress ratios; breakdown_pressure() needs no such assumption.
[[nodiscard]] inline double mohr_coulomb_wall_breakdown(double smax, double smin, double cohesion,
                                                        double friction_angle, double sigma_t) {
  const double hoop0 = 3 * smin - smax;
  return std::min(hubbert_willis(smax, smin, sigma_t),
                  cohesion * std::cos(friction_angle) + hoop0 * (1 + std::sin(friction_angle)) / 2);
}

/// Principal stresses s1 >= s2 >= s3 (Pa, TENSION POSITIVE, the order fracture criteria read) of
/// the Kirsch field of a hole of radius `a` with wall pressure `pw` (Pa) at radius r >= a and
/// angle theta (rad, from x), plane strain.
///
/// sigma_zz: plane strain holds the perturbation from the in-situ state at eps_zz = 0, so
/// d sigma_zz = nu (d s_rr + d s_tt). From the Kirsch formulas s_rr + s_tt = Sxx + Syy
/// - 2 s (Sxx - Syy) cos 2t (s = (a/r)^2; the wall-pressure terms +pw s and -pw s cancel), so,
/// compression positive, sigma_zz = Szz0 - 2 nu s (Sxx - Syy) cos 2t, independent of pw. With
/// Szz0 = nu (Sxx + Syy) this is nu (s_rr + s_tt); at the wall on the x axis it is
/// nu (3 Syy - Sxx).
[[nodiscard]] inline std::array<double, 3> kirsch_principal(double a, double pw,
                                                            const borehole_stress& f, double r,
                                                            double theta) {
  const auto k = analytic::kirsch(a, pw, f.sxx, f.syy, r, theta);
  const double s = (a / r) * (a / r);
  const double szz = f.in_situ_zz() - 2 * f.poisson * s * (f.sxx - f.syy) * std::cos(2 * theta);
  // (detail::kirsch_zz below repeats this line for the runner.)
  // Tension positive: the in-plane tensor is -[[rr, rt], [rt, tt]] in polar axes.
  const double mean = -(k.rr + k.tt) / 2, half = (k.rr - k.tt) / 2;
  const double rad = std::sqrt(half * half + k.rt * k.rt);
  std::array<double, 3> p{mean + rad, mean - rad, -szz};
  std::sort(p.begin(), p.end(), [](double x, double y) { return x > y; });
  return p;
}

/// Failure margin of the Rankine criterion, Pa: s1 - sigma_t (fails when >= 0, as evaluate()).
[[nodiscard]] inline double failure_margin(const rankine<double>& c,
                                           const std::array<double, 3>& s) noexcept {
  return s[0] - c.tensile_strength();
}

/// Failure margin of Mohr-Coulomb with tension cut-off, Pa: the larger of the tensile branch
/// s1 - sigma_t and the shear branch (s1 - s3)/2 + (s1 + s3)/2 sin(phi) - c cos(phi); fails when
/// >= 0, exactly where mohr_coulomb::evaluate() reports a failure.
[[nodiscard]] inline double failure_margin(const mohr_coulomb<double>& c,
                                           const std::array<double, 3>& s) noexcept {
  const double phi = c.friction_angle();
  const double shear =
      (s[0] - s[2]) / 2 + (s[0] + s[2]) / 2 * std::sin(phi) - c.cohesion() * std::cos(phi);
  return std::max(s[0] - c.tensile_strength(), shear);
}

/// A criterion with a failure margin (failure_margin(c, {s1, s2, s3}) >= 0 when it fails).
template <class C>
concept HasFailureMargin = FractureCriterion<C> && requires(const C c, std::array<double, 3> s) {
  { failure_margin(c, s) } -> std::convertible_to<double>;
};

/// Closed-form breakdown pressure at one point of the wall region.
struct breakdown_solution {
  double pressure = 0;  ///< P_b: smallest wall pressure at which the criterion is met, Pa
  failure_mode mode = failure_mode::none;  ///< branch that fires at P_b
  double residual = 0;                     ///< failure margin at P_b, Pa (>= 0, tiny)
  /// The criterion is already met at pw = 0 (P_b = 0: the far field alone breaks the wall,
  /// e.g. a shear breakout).
  bool fails_unpressurised = false;
  int iterations = 0;  ///< bisection steps
};

/// Solves for the wall pressure P_b at which the Kirsch stress at (r, theta) (r >= a) reaches
/// `crit`, by bisection on the failure margin g(pw). As pw rises the hoop stress grows by pw s and
/// the radial stress falls by pw s, sigma_zz is unchanged, so s1 is a maximum and s3 a minimum of
/// functions linear in pw: s1 is convex and s3 concave in pw, and so is any margin that rises with
/// s1 and falls with s3 (Rankine, Mohr-Coulomb: g convex). With g(0) < 0 the root in (0, inf) is
/// therefore unique; the bisection brackets it to 1e-13 relative. Throws std::invalid_argument
/// naming the field for a bad `a`, `r`, `theta` or stress, std::runtime_error if the criterion is
/// not met below 1e15 Pa.
template <HasFailureMargin Criterion>
[[nodiscard]] breakdown_solution breakdown_pressure(const Criterion& crit, double a,
                                                    const borehole_stress& f, double r,
                                                    double theta) {
  if (!(a > 0) || !std::isfinite(a))
    throw std::invalid_argument("breakdown_pressure: 'a' (hole radius) must be finite and > 0 m");
  if (!(r >= a) || !std::isfinite(r))
    throw std::invalid_argument("breakdown_pressure: 'r' must be finite and >= a");
  if (!std::isfinite(theta))
    throw std::invalid_argument("breakdown_pressure: 'theta' must be finite");
  if (!std::isfinite(f.sxx) || !std::isfinite(f.syy) || !std::isfinite(f.in_situ_zz()))
    throw std::invalid_argument("breakdown_pressure: 'sxx', 'syy' and 'szz' must be finite Pa");
  if (!(f.poisson > -1 && f.poisson < 0.5))
    throw std::invalid_argument("breakdown_pressure: 'poisson' must lie in (-1, 0.5)");
  auto g = [&](double pw) {
    return double(failure_margin(crit, kirsch_principal(a, pw, f, r, theta)));
  };
  auto mode_at = [&](double pw) {
    const auto s = kirsch_principal(a, pw, f, r, theta);
    return crit.evaluate(s[0], s[1], s[2]);
  };
  breakdown_solution out;
  const double g0 = g(0);
  if (g0 >= 0) {
    out.fails_unpressurised = true;
    out.residual = g0;
    out.mode = mode_at(0);
    return out;
  }
  double lo = 0, hi = 1e6;
  while (g(hi) < 0) {
    lo = hi;
    hi *= 2;
    if (hi > 1e15)
      throw std::runtime_error("breakdown_pressure: the criterion is not met below 1e15 Pa");
  }
  while (hi - lo > 1e-13 * hi && out.iterations < 200) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) >= 0 ? hi : lo) = mid;
    ++out.iterations;
  }
  out.pressure = hi;  // the criterion is met at hi (g(hi) >= 0), not at lo
  out.residual = g(hi);
  out.mode = mode_at(hi);
  return out;
}

/// Closed-form breakdown on a circle of radius r: the angle where the criterion is met first.
struct ring_breakdown {
  breakdown_solution solution;  ///< at the critical angle
  double r = 0;                 ///< m
  double theta = 0;             ///< critical angle in [0, pi), rad (the field is pi-periodic)
};

/// Smallest breakdown pressure over theta on the circle of radius r >= a (e.g. r = a + dx/2, the
/// first particle row), found on a grid of `samples` angles over [0, pi) and refined by
/// golden-section search around the best grid point.
template <HasFailureMargin Criterion>
[[nodiscard]] ring_breakdown ring_breakdown_pressure(const Criterion& crit, double a,
                                                     const borehole_stress& f, double r,
                                                     int samples = 720) {
  if (samples < 8 || samples > 100000)
    throw std::invalid_argument("ring_breakdown_pressure: 'samples' must lie in [8, 100000]");
  const double pi = std::numbers::pi, step = pi / samples;
  auto pb = [&](double t) {
    const auto s = breakdown_pressure(crit, a, f, r, t);
    return s.fails_unpressurised ? -s.residual : s.pressure;  // breakout ranks first
  };
  int best = 0;
  double best_p = pb(0);
  for (int k = 1; k < samples; ++k)
    if (const double p = pb(k * step); p < best_p) {
      best_p = p;
      best = k;
    }
  double lo = (best - 1) * step, hi = (best + 1) * step;
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  double t1 = hi - ratio * (hi - lo), t2 = lo + ratio * (hi - lo);
  double p1 = pb(t1), p2 = pb(t2);
  for (int it = 0; it < 60; ++it) {
    if (p1 < p2) {
      hi = t2;
      t2 = t1;
      p2 = p1;
      t1 = hi - ratio * (hi - lo);
      p1 = pb(t1);
    } else {
      lo = t1;
      t1 = t2;
      p1 = p2;
      t2 = lo + ratio * (hi - lo);
      p2 = pb(t2);
    }
  }
  double theta = 0.5 * (lo + hi);
  if (pb(theta) > best_p) theta = best * step;
  theta = std::fmod(theta + pi, pi);
  return {breakdown_pressure(crit, a, f, r, theta), r, theta};
}

// ---- SPH runner ---------------------------------------------------------------------------------

/// Parameters of the breakdown case: a square plate 2b x 2b with a central well of radius a,
/// filled with water particles whose pressure p_l the 2P-IKSPH loading ramps; far-field stresses
/// (compression positive magnitudes, Pa) held by a boundary stress layer.
/// Particle layout of the breakdown case.
enum class breakdown_layout {
  rings,    ///< concentric rings around the well (smooth wall), disc of radius b
  lattice,  ///< square lattice 2b x 2b, well sites turned to water (staircase wall)
};

/// Initial stress of the breakdown case's solid particles.
enum class breakdown_start {
  /// The uniform far field (sigma_zz of plane strain): the SPH builds the hole's stress
  /// concentration and carries the whole water load (p_l rises from 0 at `approach_rate`).
  in_situ,
  /// The Kirsch field of the unpressurised hole: the SPH carries the whole water load.
  kirsch,
  /// The closed form at the start pressure p0 itself: the SPH carries only the load added by
  /// the ramp beyond p0 (a diagnostic: it hides the SPH error of the first (p0 / P_b) of the load).
  closed_form_at_start,
};

struct breakdown_parameters {
  breakdown_layout layout = breakdown_layout::rings;
  breakdown_start start = breakdown_start::in_situ;
  double young = 17e9, poisson = 0.14, density = 2600;  ///< the paper's rock
  double cohesion = 25e6, friction_deg = 45;            ///< Mohr-Coulomb (paper), Pa and deg
  double tensile = 25.5e6;                              ///< sigma_t, Pa (both criteria)
  double radius = 0.05;                                 ///< well radius a, m
  double half_width = 0.2;       ///< plate half width b, m (a multiple of dx)
  double sxx = 10e6, syy = 5e6;  ///< far field, Pa, compression positive
  int cells_per_radius = 8;      ///< a / dx
  double h_over_dx = 1.3;
  double cfl = 0.3;
  /// p_l rises at `approach_rate` Pa/step to p0 = start_fraction * P_b (P_b: the closed form
  /// over the first-row particles, at their own positions; with closed_form_at_start p_l starts
  /// at p0), is held there for `hold_steps`, then ramps at `rate` Pa/step.
  double start_fraction = 0.8;
  double start_pressure = 0;  ///< if > 0: p0 in Pa, overriding start_fraction
  std::size_t hold_steps = 1500;
  double approach_rate = 20000;  ///< Pa/step, from 0 to p0
  double rate = 2000;            ///< Pa/step, from p0 on
  /// After the first failure p_l is held and the run goes on until a failure lies `grow_reach`
  /// (m) beyond the wall, or for at most `grow_steps` steps.
  double grow_reach = 0.05;
  std::size_t grow_steps = 400;
  std::size_t max_steps = 40000;
  std::size_t check_every = 10;  ///< steps between failure checks and layer updates
  /// Damping gamma = damping_factor * 2 pi c_s / (2 b) (1: near critical for the plate's lowest
  /// mode, as in the Kirsch case).
  double damping_factor = 1;

  void validate() const {
    auto need = [](bool ok, const char* what) {
      if (!ok) throw std::invalid_argument(std::string("breakdown_parameters: ") + what);
    };
    need(radius > 0 && std::isfinite(radius), "'radius' must be finite and > 0 m");
    need(cells_per_radius >= 2 && cells_per_radius <= 64, "'cells_per_radius' must lie in [2, 64]");
    need(half_width > 2 * radius && std::isfinite(half_width),
         "'half_width' must be finite and > 2 'radius'");
    need(std::isfinite(sxx) && std::isfinite(syy), "'sxx' and 'syy' must be finite Pa");
    need(start_fraction > 0 && start_fraction <= 1, "'start_fraction' must lie in (0, 1]");
    need(start_pressure >= 0 && std::isfinite(start_pressure),
         "'start_pressure' must be finite and >= 0 Pa (0: use start_fraction)");
    need(rate > 0 && std::isfinite(rate), "'rate' must be finite and > 0 Pa/step");
    need(approach_rate > 0 && std::isfinite(approach_rate),
         "'approach_rate' must be finite and > 0 Pa/step");
    need(check_every >= 1, "'check_every' must be >= 1");
    need(damping_factor >= 0 && std::isfinite(damping_factor),
         "'damping_factor' must be finite and >= 0");
    need(tensile >= 0 && cohesion >= 0, "'tensile' and 'cohesion' must be >= 0 Pa");
  }
};

/// A failed particle of the SPH run.
struct breakdown_failure {
  double x, y;       ///< position, m
  double pressure;   ///< p_l when it failed, Pa
  std::size_t step;  ///< step of the failure
  bool tensile;      ///< tensile (true) or shear (false) branch
  double angle_deg;  ///< angle from the S_max axis, folded into [0, 90] deg
};

/// A first-row particle at the end of the hold (p_l = p0): polar stresses, COMPRESSION positive,
/// SPH and closed form, and the failure margins (Pa).
struct breakdown_row_sample {
  double r, theta;  ///< reference position, m and rad
  double srr, stt, srt, szz;
  double srr_exact, stt_exact, srt_exact, szz_exact;
  double margin, margin_exact;
};

struct breakdown_result {
  double dx = 0;
  double start_pressure = 0;       ///< p_l of the hold phase, Pa
  breakdown_solution wall;         ///< closed form at r = a on the S_max axis
  ring_breakdown wall_ring;        ///< closed form at r = a, critical angle
  ring_breakdown row;              ///< closed form at r1 = a + dx/2, critical angle
  ring_breakdown row_particles;    ///< closed form at the first-row particles' own positions
  bool broke = false;              ///< an SPH particle failed before max_steps
  bool broke_in_hold = false;      ///< it failed before the ramp (result only an upper bound)
  double pressure = 0;             ///< SPH breakdown: p_l at the first failure, Pa
  std::size_t step = 0;            ///< its step
  bool tensile = false;            ///< its branch
  std::size_t first_failures = 0;  ///< particles failing at that step
  double first_angle_deg = 0;      ///< largest angle from the S_max axis among them
  double first_r = 0;              ///< radius of the first failure (smallest at that step), m
  std::size_t failed = 0;          ///< failed particles (tensile/shear) at the end
  double crack_angle_deg = 0;      ///< mean angle from S_max of failures at r > a + dx
  double crack_angle_max_deg = 0;  ///< largest such angle
  double crack_reach = 0;          ///< largest r - a of the failures, m
  /// Principal axis of the failed particles' positions (second moment about the well centre):
  /// its angle from the S_max axis (deg, in [0, 90]) and the elongation sqrt(l1 / l2) (1 for a
  /// ring of failures, large for a straight crack).
  double crack_axis_deg = 0, crack_elongation = 1;
  /// At the end of the hold: the largest first-row failure margin, SPH and closed form (Pa),
  /// and the closed-form margin of the same particle: how far the SPH wall stress is off.
  double hold_margin_sph = 0, hold_margin_exact = 0, hold_margin_exact_same = 0;
  std::vector<breakdown_failure> failures;
  std::vector<breakdown_row_sample> hold_row;  ///< the first row at the end of the hold
  std::size_t particles = 0, steps = 0;
  double seconds = 0;

  /// Relative error of the SPH breakdown against the closed form at r1 = a + dx/2.
  [[nodiscard]] double error_row() const { return pressure / row.solution.pressure - 1; }
  /// Relative error against the closed form at the first-row particles' positions.
  [[nodiscard]] double error_particles() const {
    return pressure / row_particles.solution.pressure - 1;
  }
};

namespace detail {

/// sigma_zz of plane strain around the hole, compression positive (see kirsch_principal).
inline double kirsch_zz(const borehole_stress& f, double a, double r, double theta) {
  const double s = (a / r) * (a / r);
  return f.in_situ_zz() - 2 * f.poisson * s * (f.sxx - f.syy) * std::cos(2 * theta);
}

/// The criterion the closed forms use: Config::fracture, or the inner criterion of a
/// surface_extrapolated wrapper (judged at the wall, it is compared with the same closed forms).
template <class F>
struct closed_form_criterion {
  using type = F;
  static F wrap(const F& f) { return f; }
};
template <class I>
struct closed_form_criterion<surface_extrapolated<I>> {
  using type = I;
  static surface_extrapolated<I> wrap(const I& f) { return surface_extrapolated<I>(f); }
};

template <class Fracture>
Fracture make_criterion(const breakdown_parameters& prm) {
  if constexpr (std::is_constructible_v<Fracture, double, double, double>)
    return Fracture(prm.cohesion, prm.friction_deg * std::numbers::pi / 180, prm.tensile);
  else
    return Fracture(prm.tensile);
}

template <class Eos>
Eos make_eos(double bulk, double rho0) {
  if constexpr (std::is_constructible_v<Eos, double, double>)
    return Eos(bulk, rho0);
  else
    return Eos(typename Eos::parameters{rho0, bulk});
}

/// Tension-positive Cartesian tensor of the compression-positive Kirsch field at x.
inline tensor_t<double, 2> kirsch_cartesian(double a, double pw, double sxx, double syy,
                                            const vector_t<double, 2>& x) {
  const double r = std::max(x.norm(), a), th = std::atan2(x[1], x[0]);
  const double c = std::cos(th), sn = std::sin(th);
  const auto ex = analytic::kirsch(a, pw, sxx, syy, r, th);
  tensor_t<double, 2> sg;
  sg(0, 0) = -(c * c * ex.rr + sn * sn * ex.tt - 2 * c * sn * ex.rt);
  sg(1, 1) = -(sn * sn * ex.rr + c * c * ex.tt + 2 * c * sn * ex.rt);
  sg(0, 1) = sg(1, 0) = -((ex.rr - ex.tt) * c * sn + ex.rt * (c * c - sn * sn));
  return sg;
}

/// Particles (solid, then water, then boundary) and the confining layer of a layout.
struct built_plate {
  particle_set<2, double> particles;
  stress_layer<2, double> layer;
};

/// The lattice plate 2b x 2b (sites at (k + 1/2) dx), sites at r < a turned into water, a
/// confining layer on all sides.
inline built_plate build_lattice(double a, double b, double dx, double rho0, double sxx, double syy,
                                 int layers) {
  using vec = vector_t<double, 2>;
  auto blk = scene::make_block<2>({vec(-b, -b), vec(b, b)}, dx, rho0);
  for (std::size_t i = 0; i < blk.particles.n_real; ++i)
    if (blk.particles.x[i].norm() < a)
      blk.particles.state[i] = static_cast<std::uint8_t>(particle_state::water);
  tensor_t<double, 2> far;
  far << -sxx, 0, 0, -syy;
  auto layer = scene::add_stress_layer(blk, scene::all_sides, layers, far);
  return {std::move(blk.particles), std::move(layer)};
}

/// Concentric rings of spacing dx: solid rings at r = a + (k + 1/2) dx up to the outer radius b,
/// water rings at r = a - (k + 1/2) dx (and a centre particle), `layers` boundary rings outside
/// b, each following the nearest particle of the outermost solid ring. Each ring is
/// scene::add_ring's (the app's ring wells use the same rings): a multiple of 4 particles, one of
/// them on the x axis, spaced as close to dx as that allows; a particle's mass is rho0 times its
/// cell area dx * 2 pi r / n. The wall is then a smooth circle
/// (the lattice carves it as a staircase, whose corners concentrate the hoop stress).
inline built_plate build_rings(double a, double b, double dx, double rho0, int layers) {
  using vec = vector_t<double, 2>;
  const double pi = std::numbers::pi;
  built_plate out;
  auto& ps = out.particles;
  auto ring = [&](double r, bool boundary, std::uint8_t state) {
    const std::size_t first = ps.size();
    scene::add_ring(ps, vec(0, 0), r, dx, rho0, boundary);
    if (!boundary)
      for (std::size_t i = first; i < ps.size(); ++i) ps.state[i] = state;
  };
  const int solid = static_cast<int>(std::lround((b - a) / dx));
  std::size_t outer_begin = 0;
  for (int k = 0; k < solid; ++k) {
    outer_begin = ps.size();
    ring(a + (k + 0.5) * dx, false, 0);
  }
  const std::size_t n_outer = ps.size() - outer_begin;
  const auto water = static_cast<std::uint8_t>(particle_state::water);
  for (double r = a - 0.5 * dx; r > 0.75 * dx; r -= dx) ring(r, false, water);
  ps.add(vec(0, 0), rho0 * dx * dx, rho0);
  ps.state.back() = water;
  const double r_out = a + solid * dx;
  for (int k = 0; k < layers; ++k) {
    const std::size_t first = ps.size();
    ring(r_out + (k + 0.5) * dx, true, 0);
    for (std::size_t g = first; g < ps.size(); ++g) {
      const double t = std::atan2(ps.x[g][1], ps.x[g][0]);
      const double u = std::fmod(t / (2 * pi) + 1, 1.0) * double(n_outer);
      const std::size_t j = static_cast<std::size_t>(std::lround(u)) % n_outer;
      out.layer.partner.push_back(static_cast<index_type>(outer_begin + j));
    }
  }
  return out;
}

}  // namespace detail

/// Runs the breakdown case through `Config` (2D; boundary iksph::stress_layer<2>, fluid loading
/// iksph::two_phase_loading, fracture iksph::rankine or iksph::mohr_coulomb; any pair rule).
///
/// Set-up: the well's particles (r < a) are water; the solid is the ring disc of radius b
/// (default; first row exactly at r1 = a + dx/2) or the lattice plate 2b x 2b (no hole carved,
/// so the first row is a staircase at r = a + O(dx/2): on the x axis at
/// r = sqrt(8.5^2 + 0.5^2) dx = a + 0.515 dx for a/dx = 8). The solid starts at the stress chosen
/// by `start` (sigma_zz of plane strain, see kirsch_principal); the confining layer carries the
/// Kirsch stress of the current p_l (updated every `check_every` steps, so the finite plate has the
/// infinite plate's field); the plate is damped for quasi-static loading. p_l rises to p0 at
/// `approach_rate`, is held for `hold_steps`, then rises at `rate`; the SPH breakdown pressure is
/// p_l at the first failure event; p_l is then held (up to `grow_steps`, until the crack reaches
/// `grow_reach`) to see where the crack goes. Angles are measured from the S_max axis (x when
/// sxx >= syy).
template <class Config>
breakdown_result run_breakdown(const breakdown_parameters& prm) {
  static_assert(Config::dimension == 2, "run_breakdown: Config must be two-dimensional");
  using st = stepper<Config>;
  using vec = vector_t<double, 2>;
  prm.validate();
  const double pi = std::numbers::pi;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double a = prm.radius, dx = a / prm.cells_per_radius, h = prm.h_over_dx * dx;
  const double b = std::round(prm.half_width / dx) * dx;
  using closed_form = detail::closed_form_criterion<typename Config::fracture>;
  const auto crit = detail::make_criterion<typename closed_form::type>(prm);
  const borehole_stress field{prm.sxx, prm.syy, prm.poisson};
  const bool x_axis = prm.sxx >= prm.syy;
  auto axis_angle = [&](const vec& x) {  // angle from the S_max axis, folded into [0, 90] deg
    const double ax = std::abs(x[0]), ay = std::abs(x[1]);
    return std::atan2(x_axis ? ay : ax, x_axis ? ax : ay) * 180 / pi;
  };

  breakdown_result res;
  res.dx = dx;
  res.wall = breakdown_pressure(crit, a, field, a, x_axis ? 0.0 : pi / 2);
  res.wall_ring = ring_breakdown_pressure(crit, a, field, a);
  res.row = ring_breakdown_pressure(crit, a, field, a + dx / 2);

  const auto kernel = typename Config::kernel(h);
  const int layers = static_cast<int>(std::ceil(kernel.support() / dx));
  auto built = prm.layout == breakdown_layout::lattice
                   ? detail::build_lattice(a, b, dx, mat.density, prm.sxx, prm.syy, layers)
                   : detail::build_rings(a, b, dx, mat.density, layers);
  auto& ps0 = built.particles;
  auto& layer = built.layer;
  // First row: solid particles within 1.5 dx of the wall.
  std::vector<std::size_t> first_row;
  for (std::size_t i = 0; i < ps0.n_real; ++i) {
    const double r = ps0.x[i].norm();
    if (r >= a && r < a + 1.5 * dx) first_row.push_back(i);
  }
  res.row_particles.solution.pressure = std::numeric_limits<double>::infinity();
  for (const std::size_t i : first_row) {
    const double r = ps0.x[i].norm(), th = std::atan2(ps0.x[i][1], ps0.x[i][0]);
    const auto s = breakdown_pressure(crit, a, field, r, th);
    if (!s.fails_unpressurised && s.pressure < res.row_particles.solution.pressure)
      res.row_particles = {s, r, std::fmod(th + 2 * pi, pi)};
  }
  const double p0 = prm.start_pressure > 0
                        ? prm.start_pressure
                        : prm.start_fraction * res.row_particles.solution.pressure;
  res.start_pressure = p0;

  auto set_layer = [&](auto& lay, const auto& ps, double pw) {
    lay.sigma_particle.resize(ps.boundary_count());
    for (std::size_t k = 0; k < ps.boundary_count(); ++k)
      lay.sigma_particle[k] =
          detail::kirsch_cartesian(a, pw, prm.sxx, prm.syy, ps.x[ps.n_real + k]);
  };
  const bool from_p0 = prm.start == breakdown_start::closed_form_at_start;
  set_layer(layer, ps0, from_p0 ? p0 : 0.0);
  const auto eos = detail::make_eos<typename Config::eos>(mat.bulk_modulus(), mat.density);
  // Initial stress, particle by particle (p from the EOS via Newton).
  tensor_t<double, 2> far;
  far << -prm.sxx, 0, 0, -prm.syy;
  for (std::size_t i = 0; i < ps0.n_real; ++i) {
    if (ps0.x[i].norm() < a) continue;  // water: cleared by the stepper
    const double r = ps0.x[i].norm(), th = std::atan2(ps0.x[i][1], ps0.x[i][0]);
    const bool uniform = prm.start == breakdown_start::in_situ;
    const tensor_t<double, 2> sg =
        uniform ? far : detail::kirsch_cartesian(a, from_p0 ? p0 : 0.0, prm.sxx, prm.syy, ps0.x[i]);
    const double szz = uniform ? -field.in_situ_zz() : -detail::kirsch_zz(field, a, r, th);
    const double p = -(sg.trace() + szz) / 3;
    double rho = mat.density * (1 + p / mat.bulk_modulus());
    for (int it = 0; it < 50; ++it) {
      const double d = rho * 1e-7;
      const double step = (eos.pressure(rho, 0) - p) /
                          ((eos.pressure(rho + d, 0) - eos.pressure(rho - d, 0)) / (2 * d));
      rho -= step;
      if (std::abs(step) < rho * 1e-15) break;
    }
    ps0.p[i] = p;
    ps0.tau[i] = sg + p * tensor_t<double, 2>::Identity();
    ps0.tau_zz[i] = szz + p;
    ps0.rho[i] = rho;
    ps0.e[i] = 0;
  }

  typename st::policies pol{kernel, eos, typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(prm.cfl)};
  pol.boundary = layer;
  pol.fracture = closed_form::wrap(crit);
  pol.fluid_loading.schedule.balance_steps = 0;
  pol.fluid_loading.schedule.rate = from_p0 ? 0 : prm.approach_rate;
  pol.fluid_loading.schedule.initial_pressure = from_p0 ? p0 : 0;
  pol.fluid_loading.schedule.max_pressure = p0;
  pol.integrator.set_damping(prm.damping_factor * 2 * pi * mat.s_wave_speed() / (2 * b));
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(ps0), pol);
  res.particles = s.particles().n_real;

  auto first_failure = [&]() -> const typename st::event_type* {
    for (const auto& e : s.events())
      if (e.kind != event_kind::wetted) return &e;
    return nullptr;
  };
  // Approach p0 (unless already there), then hold.
  const std::size_t approach =
      from_p0 ? 0 : static_cast<std::size_t>(std::ceil(p0 / prm.approach_rate));
  while (s.step_count() < approach + prm.hold_steps && !first_failure()) {
    s.run(prm.check_every);
    set_layer(s.policy().boundary, s.particles(), s.water_pressure());
  }
  if (first_failure()) {
    res.broke_in_hold = true;
  } else {
    // Diagnostic: the most critical first-row particle, SPH against the closed form at p0.
    const auto& ps = s.particles();
    res.hold_margin_sph = res.hold_margin_exact = -std::numeric_limits<double>::infinity();
    for (const std::size_t i : first_row) {
      const auto sp = principal_stresses<double, 2>(ps.stress(i), ps.stress_zz(i));
      const double m_sph = failure_margin(crit, sp);
      const double r = ps.x0[i].norm(), th = std::atan2(ps.x0[i][1], ps.x0[i][0]);
      const double m_ex = failure_margin(crit, kirsch_principal(a, p0, field, r, th));
      const double c = std::cos(th), sn = std::sin(th);
      const tensor_t<double, 2> sg = -ps.stress(i);
      const auto ex = analytic::kirsch(a, p0, prm.sxx, prm.syy, r, th);
      res.hold_row.push_back({r, th, c * c * sg(0, 0) + 2 * c * sn * sg(0, 1) + sn * sn * sg(1, 1),
                              sn * sn * sg(0, 0) - 2 * c * sn * sg(0, 1) + c * c * sg(1, 1),
                              (sg(1, 1) - sg(0, 0)) * c * sn + sg(0, 1) * (c * c - sn * sn),
                              -ps.stress_zz(i), ex.rr, ex.tt, ex.rt,
                              detail::kirsch_zz(field, a, r, th), m_sph, m_ex});
      if (m_sph > res.hold_margin_sph) {
        res.hold_margin_sph = m_sph;
        res.hold_margin_exact_same = m_ex;
      }
      res.hold_margin_exact = std::max(res.hold_margin_exact, m_ex);
    }
    // Ramp from p0 at `rate` Pa/step: pressure(n) = p0 + rate (n - balance_steps).
    auto& sch = s.policy().fluid_loading.schedule;
    sch.initial_pressure = p0;
    sch.max_pressure = 1e12;
    sch.balance_steps = s.step_count();
    sch.rate = prm.rate;
    while (s.step_count() < prm.max_steps && !first_failure()) {
      s.run(prm.check_every);
      set_layer(s.policy().boundary, s.particles(), s.water_pressure());
    }
  }
  if (const auto* e = first_failure()) {
    res.broke = true;
    res.pressure = e->pressure;
    res.step = e->step;
    res.tensile = e->kind == event_kind::tensile_failure;
    res.first_r = std::numeric_limits<double>::infinity();
    for (const auto& f : s.events())
      if (f.kind != event_kind::wetted && f.step == e->step) {
        ++res.first_failures;
        res.first_angle_deg = std::max(res.first_angle_deg, axis_angle(f.position));
        res.first_r = std::min(res.first_r, f.position.norm());
      }
    // Hold p_l and let the crack grow.
    auto& sch = s.policy().fluid_loading.schedule;
    sch.max_pressure = std::max(sch.initial_pressure, s.water_pressure());
    const std::size_t stop = s.step_count() + prm.grow_steps;
    auto reach = [&] {
      double m = 0;
      for (const auto& f : s.events()) m = std::max(m, f.position.norm() - a);
      return m;
    };
    while (s.step_count() < stop && reach() < prm.grow_reach)
      s.run(std::min(prm.check_every, stop - s.step_count()));
  }
  double sum_angle = 0, mxx = 0, myy = 0, mxy = 0;
  std::size_t outside = 0;
  for (const auto& f : s.events()) {
    if (f.kind == event_kind::wetted) continue;
    const double ang = axis_angle(f.position), r = f.position.norm();
    res.failures.push_back({f.position[0], f.position[1], f.pressure, f.step,
                            f.kind == event_kind::tensile_failure, ang});
    res.crack_reach = std::max(res.crack_reach, r - a);
    mxx += f.position[0] * f.position[0];
    myy += f.position[1] * f.position[1];
    mxy += f.position[0] * f.position[1];
    if (r > a + dx) {
      sum_angle += ang;
      res.crack_angle_max_deg = std::max(res.crack_angle_max_deg, ang);
      ++outside;
    }
  }
  res.failed = res.failures.size();
  if (res.failed) {
    const double half = (mxx - myy) / 2, rad = std::hypot(half, mxy), mean = (mxx + myy) / 2;
    const double axis = std::abs(0.5 * std::atan2(2 * mxy, mxx - myy)) * 180 / pi;  // from x
    res.crack_axis_deg = x_axis ? axis : 90 - axis;
    res.crack_elongation = mean - rad > 0 ? std::sqrt((mean + rad) / (mean - rad)) : 1e9;
  }
  res.crack_angle_deg = outside ? sum_angle / double(outside) : 0;
  res.steps = s.step_count();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace iksph::cases
