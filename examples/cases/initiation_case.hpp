// Fracture initiation under refinement (issue #15 item 4): the first failure of a pressurised
// slit (a water-filled notch in a plate) or the HF initiation of the paper's HF-NF model, with a
// local or a regularised criterion (fracture/regularised.hpp), stopped at the first initiation.
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <ctime>
#include <optional>
#include <vector>

#include "iksph/analysis/characteristic_loads.hpp"
#include "iksph/analytic/crack.hpp"
#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/correction/randles_libersky.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/fracture/regularised.hpp"
#include "iksph/hourglass/ganzenmueller.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/hfnf_model.hpp"

namespace iksph::cases {

/// The 2P-IKSPH preset with the criterion `Inner` wrapped by regularised<> (l_c at run time).
template <class Inner>
struct regularised_iksph : presets::two_phase_iksph<2> {
  using fracture = regularised<Inner>;
};

/// The same with the opening rule (moving ghosts with shielding, interaction/pair_rule.hpp):
/// the water-filled slit's faces carry the water pressure and open as Sneddon's crack does
/// (docs/validation.md, "Pressurised crack"), where the paper's rule over-opens 1.4-1.6 x.
template <class Inner>
struct regularised_opening : regularised_iksph<Inner> {
  using pair_rule = extrapolated_pair_rule<double, true>;
};

/// `Base` with gradient correction and hourglass control (randles_libersky +
/// ganzenmueller_hourglass). Needed with a regularised criterion at fine resolution: the tip
/// particles then carry several times the strength before the average does, and without
/// hourglass control a zero-energy mode grows there under slow loading and unloads the
/// averaging region (measured at a/dx = 20: the averaged s1 falls to 0.64 of the continuum's,
/// docs/validation.md, "Regularised initiation").
template <class Base>
struct stabilised : Base {
  using correction = randles_libersky<2>;
  using hourglass = ganzenmueller_hourglass<double>;
};

enum class initiation_geometry {
  hfnf,  ///< the paper's HF-NF model (Sect. 6.2, case B2): a well, two HFs, two NFs
  slit,  ///< a square plate with one water-filled slit along x through its centre, no well
};

struct initiation_parameters {
  initiation_geometry geometry = initiation_geometry::hfnf;
  int cells = 100;         ///< particles along x
  double length = 0;       ///< l_c, m (0: the local criterion)
  bool rankine = false;    ///< Rankine (sigma_t) instead of Mohr-Coulomb (c, phi, sigma_t)
  bool prefilter = true;   ///< regularised_filter::convex (false: off)
  bool opening = false;    ///< the opening pair rule (regularised_opening) instead of the paper's
  bool stabilise = false;  ///< gradient correction + hourglass control (stabilised<>)
  /// Slit only: the boundary layer carries the Westergaard field of the slit at the current
  /// pressure (analytic/crack.hpp), so the plate is a window of an infinite one (false: the
  /// layer holds the confining stress, a finite plate).
  bool infinite = false;
  /// Slit only, > 0: a probe instead of an initiation run. The criterion never fails; the run
  /// follows the same loading path and stops once p_l reaches `probe` Pa (after the hold, with
  /// a fast ramp), then samples the row above the slit's line ahead of the tip
  /// (initiation_result::probe).
  double probe = 0;
  double young = 17e9, poisson = 0.14, density = 2600;  ///< the paper's rock
  double cohesion = 25e6, friction_deg = 45, tensile = 25.5e6;
  double sx = 10e6, sy = 10e6;     ///< confining stresses, Pa, compression positive
  double half_width = 0.5;         ///< the plate is [-w, w]^2, m
  double slit_half_length = 0.02;  ///< slit: from (-a, 0) to (a, 0), m
  /// Loading rate, Pa/step at `reference_cells` and CFL 0.3; at `cells` it is scaled by
  /// reference/cells and by cfl/0.3 (the step scales with dx and the CFL number: the same Pa/s).
  double rate = 200;
  int reference_cells = 300;
  std::size_t balance_steps = 3000;  ///< at reference_cells (scaled like the steps)
  /// Ramp at `fast_factor` times the rate up to `fast_to` Pa, hold `hold_steps` (at
  /// reference_cells, scaled), then the rate from there (0: no fast ramp).
  double fast_to = 0, fast_factor = 10;
  std::size_t hold_steps = 3000;
  double cfl = 0.3;
  std::size_t max_steps = 2000000;  ///< at `cells` (not scaled)
  std::size_t progress_every = 0;   ///< print step and pressure to stderr this often (0: never)
};

struct initiation_result {
  std::optional<characteristic_load<double>> initiation;  ///< HF initiation (hfnf) or first failure
  std::optional<characteristic_load<double>> first_failure;  ///< first failure event anywhere
  std::size_t particles = 0, steps = 0;
  double wall_seconds = 0, cpu_seconds = 0;
  /// initiation_parameters::probe: one row per particle of the first row above the slit line
  /// (0 < y < dx), a - l_c/2 <= x <= a + 3 l_c/2; the field at the final pressure `pressure`.
  struct probe_row {
    double x, y;                  ///< m
    double syy, syy_exact;        ///< SPH and Westergaard sigma_yy, Pa (tension positive)
    double avg_s1, avg_s1_exact;  ///< averaged s1 over l_c: SPH (filter off) and continuum, Pa
  };
  std::vector<probe_row> probe;
  double pressure = 0;  ///< p_l when the run stopped, Pa
};

/// Runs the case with `Config` (regularised_iksph<Inner> or regularised_opening<Inner>, either
/// possibly wrapped in stabilised<>; Inner = mohr_coulomb<> or rankine<>) until its initiation
/// (or, with `prm.probe`, until p_l reaches the probe pressure).
template <class Config>
initiation_result run_initiation_with(const initiation_parameters& prm) {
  using config = Config;
  using Inner = typename config::fracture::inner_type;
  using st = stepper<config>;
  const double pi = 3.14159265358979323846;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double dx = 2 * prm.half_width / prm.cells, h = 1.3 * dx;
  const double scale = double(prm.cells) / prm.reference_cells;
  const auto scaled = [&](std::size_t n) {
    return static_cast<std::size_t>(std::llround(double(n) * scale));
  };
  const auto kernel = typename config::kernel(h);
  const typename config::eos eos({mat.density, mat.bulk_modulus()});
  scene::hfnf_model<> m;
  m.plate = {{-prm.half_width, -prm.half_width}, {prm.half_width, prm.half_width}};
  m.dx = dx;
  m.density = mat.density;
  if (prm.geometry == initiation_geometry::hfnf) {
    m.network = scene::paper_fracture_network<double>();
  } else {
    const double a = prm.slit_half_length;
    m.network.hydraulic.push_back({vector_t<double, 2>(-a, 0), vector_t<double, 2>(a, 0)});
  }
  m.sigma_x = prm.sx;
  m.sigma_y = prm.sy;
  m.support = kernel.support();
  m.poisson = prm.poisson;
  auto model = scene::build_hfnf(m, eos);
  scene::hfnf_kirsch_layer<double> window;  // the Westergaard field on the layer, per Pa
  if (prm.infinite && prm.geometry == initiation_geometry::slit) {
    const auto& ps = model.particles;
    for (std::size_t g = ps.n_real; g < ps.size(); ++g) {
      const auto f =
          analytic::westergaard(1.0, prm.slit_half_length, prm.poisson, ps.x[g][0], ps.x[g][1]);
      tensor_t<double, 2> t;
      t << f.xx, f.xy, f.xy, f.yy;
      window.per_pascal.push_back(t);
      window.at_zero.push_back(tensor_t<double, 2>::Zero());
    }
    window.apply(model.boundary, 0.0);
  }
  typename st::policies pol{kernel, eos, typename config::stress_model(mat.shear_modulus()),
                            typename config::integrator(prm.cfl)};
  pol.boundary = model.boundary;
  const bool probing = prm.probe > 0 && prm.geometry == initiation_geometry::slit;
  const double strength = probing ? 1e15 : prm.tensile;  // a probe never fails (1e15 Pa)
  Inner inner = [&] {
    if constexpr (std::is_same_v<Inner, rankine<>>)
      return Inner(strength);
    else
      return Inner(probing ? 1e15 : prm.cohesion, prm.friction_deg * pi / 180, strength);
  }();
  pol.fracture = regularised<Inner>(
      inner, prm.length, prm.prefilter ? regularised_filter::convex : regularised_filter::off);
  // The step scales with dx and with the CFL number: the rate keeps its Pa/s at both.
  const double rate = prm.rate / scale * (prm.cfl / 0.3);
  auto& sch = pol.fluid_loading.schedule;
  sch.balance_steps = scaled(prm.balance_steps);
  const bool fast = prm.fast_to > 0;
  sch.rate = fast ? rate * prm.fast_factor : rate;
  if (fast) sch.max_pressure = prm.fast_to;
  const std::size_t slow_from =
      fast ? sch.balance_steps +
                 static_cast<std::size_t>(std::ceil(prm.fast_to / (rate * prm.fast_factor))) +
                 scaled(prm.hold_steps)
           : 0;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  st s(std::move(model.particles), pol);
  initiation_result res;
  res.particles = s.particles().n_real;
  bool slow = !fast;
  std::size_t seen = 0;
  while (s.step_count() < prm.max_steps) {
    if (!slow && s.step_count() >= slow_from) {
      auto& live = s.policy().fluid_loading.schedule;  // continue from fast_to at the rate
      live.balance_steps = s.step_count();
      live.initial_pressure = prm.fast_to;
      live.rate = rate;
      live.max_pressure = 1e12;
      slow = true;
    }
    s.step();
    if (window.active()) window.apply(s.policy().boundary, s.water_pressure());
    // A probe stops at p_l >= probe, but not before the hold of a fast ramp is over.
    if (probing && s.water_pressure() >= prm.probe && (!fast || s.step_count() >= slow_from)) break;
    if (prm.progress_every && s.step_count() % prm.progress_every == 0)
      std::fprintf(stderr, "step %zu, p %.4f MPa, %zu events\n", s.step_count(),
                   s.water_pressure() / 1e6, s.events().size());
    const auto& ev = s.events();
    if (ev.size() == seen) continue;
    for (std::size_t k = seen; k < ev.size() && !res.first_failure; ++k)
      if (ev[k].kind != event_kind::wetted)
        res.first_failure = characteristic_load<double>{ev[k].pressure, ev[k].step};
    seen = ev.size();
    if (prm.geometry == initiation_geometry::slit) {
      res.initiation = res.first_failure;
    } else {
      res.initiation =
          analyse_interaction(ev, model.marks, model.network, model.x0, dx).hf_initiation;
    }
    if (res.initiation) break;
  }
  res.steps = s.step_count();
  res.pressure = s.water_pressure();
  if (probing) {
    const auto& ps = s.particles();
    const double a = prm.slit_half_length, lc = prm.length, p = s.water_pressure();
    regularised<Inner> avg(inner, lc, regularised_filter::off);
    avg.prepare(criterion_view<2, double>{ps, s.neighbours(), kernel.support(), dx});
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const double x = ps.x[i][0], y = ps.x[i][1];
      if (ps.state[i] != 0 || !(y > 0 && y < dx) || x < a - lc / 2 || x > a + 1.5 * lc) continue;
      const double e =
          analytic::major_principal(analytic::averaged_westergaard(a, prm.poisson, lc, x, y));
      res.probe.push_back({x, y, ps.stress(i)(1, 1),
                           analytic::westergaard(p, a, prm.poisson, x, y).yy,
                           avg.averaged_principal(ps, i)[0], p * e});
    }
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
  return res;
}

/// run_initiation_with the criterion (`prm.rankine`), the pair rule (`prm.opening`) and the
/// stabilisation (`prm.stabilise`) asked for.
inline initiation_result run_initiation(const initiation_parameters& prm) {
  const auto pick = [&]<class Base>() {
    return prm.stabilise ? run_initiation_with<stabilised<Base>>(prm)
                         : run_initiation_with<Base>(prm);
  };
  if (prm.opening)
    return prm.rankine ? pick.template operator()<regularised_opening<rankine<>>>()
                       : pick.template operator()<regularised_opening<mohr_coulomb<>>>();
  return prm.rankine ? pick.template operator()<regularised_iksph<rankine<>>>()
                     : pick.template operator()<regularised_iksph<mohr_coulomb<>>>();
}

}  // namespace iksph::cases
