// KGD, toughness-dominated (issue #17): a single straight hydraulic fracture grows from a
// water-filled notch |x| < a0 along y = 0 under the far field (sigma_H along x, sigma_h across
// the crack), driven by a pump (loading/volume_control.hpp: inviscid, one pressure in the whole
// network). The same run first pressurises the notch slowly to its breakdown, which calibrates
// the effective toughness of the resolution, K_eff = (p_b - sigma_h) sqrt(pi a0); it then pumps
// at the rate Q and records the half-length l, the pressure and the volumes. Quasi-static
// uniform-pressure equilibrium of a crack of toughness K_eff (plane strain, E' = E / (1 - nu^2)):
//     p - sigma_h = K_eff / sqrt(pi l),    V = 2 sqrt(pi) l^{3/2} K_eff / E',
// so l(V) = (E' V / (2 sqrt(pi) K_eff))^{2/3}; with V = Q t this is the KGD toughness solution
// l(t) = 0.9324 (E' Q t / K')^{2/3}, K' = sqrt(32 / pi) K_eff.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "iksph/analytic/crack.hpp"
#include "iksph/base/material.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/loading/volume_control.hpp"
#include "iksph/scene/block.hpp"

#include "damped_plate.hpp"

namespace iksph::cases {

/// Parameters of the KGD case. Stresses are compression-positive magnitudes (the code is tension
/// positive). The plate is [-b, b] x [-b - dx/2, b + dx/2] with a particle row on y = 0; the
/// notch is the row's particles with |x| < a0 (2 a0 / dx water particles).
struct kgd_parameters {
  double young = 17e9, poisson = 0.14, density = 2600;  ///< the paper's rock
  double sigma_h = 2e6;             ///< far field across the crack (along y), Pa, compression +
  double sigma_H = 5e6;             ///< far field along the crack (along x), Pa, compression +
  double notch_half_length = 0.04;  ///< a0, m
  int cells_per_notch = 10;         ///< a0 / dx, integer in [2, 64]
  double final_ratio = 3;           ///< the run stops when l >= final_ratio * a0
  /// Plate half-width b in units of the final half-length final_ratio * a0 (rounded up to a
  /// whole number of dx).
  double width_ratio = 2;
  /// The stress layer carries the far field plus the Westergaard field of the current crack
  /// (its extent along y = 0) at the current net pressure, so that the plate is a window of an
  /// infinite one (false: the far field only, a finite plate of fixed tractions).
  bool window = true;
  double bulk_modulus = 2.2e9;  ///< K_f, Pa (the model bounds what the step carries)
  /// The notch's fluid volume the stepper does not measure (V0), as a fraction of Sneddon's
  /// notch volume at 1 MPa net pressure, 2 pi a0^2 / E' x 1 MPa (> 0: p needs a volume).
  /// The fluid's stiffness bound (loading/volume_control.hpp) is proportional to the network's
  /// volume, so V / K does not depend on V0; but while the notch is still closed (p < sigma_h)
  /// V = V0, and a small V0 then gives a K far below sigma_h: the pump stores ln(M / V) =
  /// int dp / K in compression (measured with 0.01: M / V = 900 at p = sigma_h = 2 MPa, and the
  /// pressure then hardly rises). 5 keeps K above 30 sigma_h there.
  double notch_volume_fraction = 5;
  double cfl = 0.2;  ///< moving ghosts
  /// With cubic-law flow (a Config whose fluid_loading is cubic_law_loading, fed at the notch's
  /// centre; no notch volume): the fluid's viscosity (Pa s) and residual aperture (m).
  double viscosity = 1e-3, min_aperture = 1e-7;
  /// Breakdown: the pump's first rate fills the notch's Sneddon compliance at `breakdown_rate`
  /// Pa of net pressure per period of the plate (its lowest, 2b / c_s).
  double breakdown_rate = 1e6;
  /// Growth: after the first failure the rate is set so that the volume of the closed form at
  /// l = final_ratio a0 (plus the fluid's compression at the breakdown state) is pumped over
  /// `growth_periods` periods.
  double growth_periods = 20;
  double max_growth_periods = 60;  ///< the run stops this many periods after breakdown
  /// Q, m^2/s. When > 0 the pump runs at this one rate from the start (the viscosity-dominated
  /// KGD, examples/kgd_viscous.cpp) instead of the two rates above, and the run
  /// stops at l >= final_ratio a0 or max_growth_periods periods after the start.
  double injection_rate = 0;
  std::size_t sample_every = 100;  ///< steps between history samples

  void validate() const {
    auto bad = [](const char* field, const std::string& allowed) {
      throw std::invalid_argument(std::string("kgd_parameters: '") + field + "' must be " +
                                  allowed);
    };
    if (!(young > 0) || !std::isfinite(young)) bad("young", "finite and > 0 Pa");
    if (!(poisson > -1 && poisson < 0.5)) bad("poisson", "in (-1, 0.5)");
    if (!(density > 0) || !std::isfinite(density)) bad("density", "finite and > 0 kg/m^3");
    if (!(sigma_h >= 0) || !std::isfinite(sigma_h)) bad("sigma_h", "finite and >= 0 Pa");
    if (!(sigma_H >= 0) || !std::isfinite(sigma_H)) bad("sigma_H", "finite and >= 0 Pa");
    if (!(notch_half_length > 0) || !std::isfinite(notch_half_length))
      bad("notch_half_length", "finite and > 0 m");
    if (cells_per_notch < 2 || cells_per_notch > 64) bad("cells_per_notch", "in [2, 64]");
    if (!(final_ratio > 1) || !std::isfinite(final_ratio)) bad("final_ratio", "finite and > 1");
    if (!(width_ratio >= 1) || !std::isfinite(width_ratio)) bad("width_ratio", "finite and >= 1");
    if (!(bulk_modulus > 0) || !std::isfinite(bulk_modulus)) bad("bulk_modulus", "> 0 Pa");
    if (!(notch_volume_fraction > 0) || !std::isfinite(notch_volume_fraction))
      bad("notch_volume_fraction", "finite and > 0");
    if (!(cfl > 0 && cfl <= 1)) bad("cfl", "in (0, 1]");
    if (!(breakdown_rate > 0) || !std::isfinite(breakdown_rate))
      bad("breakdown_rate", "finite and > 0 Pa per period");
    if (!(growth_periods > 0) || !(max_growth_periods >= growth_periods))
      bad("growth_periods", "> 0 and <= max_growth_periods");
    if (sample_every < 1) bad("sample_every", ">= 1");
    if (!(injection_rate >= 0) || !std::isfinite(injection_rate))
      bad("injection_rate", "finite and >= 0 m^2/s (0: the breakdown and growth rates)");
  }
};

/// One sample of the run (after the step).
struct kgd_sample {
  double t;         ///< s
  double pressure;  ///< the network's pressure p, Pa (absolute; p - sigma_h is the net)
  double injected;  ///< the volume pumped since the start, m^2
  double network;   ///< the network's volume V0 + opening, m^2
  double opening;   ///< the crack opening volume the fluid model measured, m^2
  /// The crack's opening from the rows beside it: the sum over the failed columns of the crack
  /// line of the jump of u_y between the particles at y = +dx and -dx, times dx, m^2 (an
  /// independent measure of what core/network_volume.hpp counts from the open water particles'
  /// face partners; measured: the model finds 15% less at 2.9 a0, a0/dx = 10).
  double row_opening;
  double half_length;    ///< l: half the extent in x of the failed particles on the crack line, m
  double centre;         ///< the centre of that extent, m
  double bulk_modulus;   ///< the K the fluid model used, Pa
  std::size_t failures;  ///< failed rock particles so far (tensile or shear events)
  /// The state just before a step with a failure (the crack of length l at its critical
  /// pressure: the discrete analogue of quasi-static growth at K = K_eff).
  bool critical;
};

struct kgd_result {
  double dx = 0, half_width = 0, period = 0;
  std::size_t particles = 0, steps = 0;
  double plane_strain_modulus = 0;  ///< E' = E / (1 - nu^2), Pa
  // Breakdown (the first failure of rock).
  bool broke = false;
  double breakdown_pressure = 0;  ///< p_b, Pa
  double breakdown_time = 0;      ///< s
  std::size_t breakdown_step = 0;
  double breakdown_x = 0, breakdown_y = 0;     ///< where the first failure happened, m
  double toughness = 0;                        ///< K_eff = (p_b - sigma_h) sqrt(pi a0), Pa m^0.5
  double breakdown_opening = 0;                ///< the measured opening at breakdown, m^2
  double breakdown_rate = 0, growth_rate = 0;  ///< the pump's two rates Q, m^2/s
  // Growth.
  double final_half_length = 0;
  std::size_t failures = 0, tensile = 0, shear = 0;
  /// Failed particles off the crack line (|y0| >= 1.5 dx) and the largest |y0| of a failure, m.
  std::size_t off_line = 0;
  double max_offset = 0;
  double seconds = 0;
  std::vector<kgd_sample> history;
};

/// Plane-strain closed forms of a uniform-pressure crack at toughness K (Pa m^0.5).
[[nodiscard]] inline double kgd_half_length(double volume, double toughness, double e_prime) {
  return std::cbrt(
      std::pow(e_prime * volume / (2 * std::sqrt(3.14159265358979323846) * toughness), 2));
}
[[nodiscard]] inline double kgd_net_pressure(double half_length, double toughness) {
  return toughness / std::sqrt(3.14159265358979323846 * half_length);
}

/// The fluid bulk modulus a model used last (volume control's, or the flow's smallest), Pa.
template <class L>
double bulk_modulus_of(const L& l) {
  if constexpr (requires { l.min_bulk_modulus(); })
    return l.min_bulk_modulus();
  else
    return l.effective_bulk_modulus();
}

/// Runs the KGD case. `Config`: a two-dimensional contact configuration (e.g.
/// presets::hydrofrac<2>) whose fluid_loading is volume_controlled_loading<double> and whose
/// fracture criterion can fail (the tips grow); the boundary is a stress_layer.
/// `configure(policies&)` may adjust the policies (the criterion's strength) before the run.
template <class Config, class Configure = void (*)(typename stepper<Config>::policies&)>
kgd_result run_kgd(
    const kgd_parameters& prm, Configure configure = [](typename stepper<Config>::policies&) {}) {
  static_assert(Config::dimension == 2, "run_kgd: Config::dimension must be 2");
  using st = stepper<Config>;
  using vec = vector_t<double, 2>;
  using ten = tensor_t<double, 2>;
  prm.validate();
  const double pi = 3.14159265358979323846;
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double a0 = prm.notch_half_length, nu = prm.poisson;
  const double dx = a0 / prm.cells_per_notch, h = 1.3 * dx;
  const double l_final = prm.final_ratio * a0;
  const double b = std::ceil(prm.width_ratio * l_final / dx - 1e-9) * dx;
  const double ep = prm.young / (1 - nu * nu);
  auto blk = scene::make_block<2>({vec(-b, -b - dx / 2), vec(b, b + dx / 2)}, dx, mat.density);
  const std::int64_t row0 = blk.cells[1] / 2;
  // Each column of the crack line: its particle on y = 0 and those at y = +dx, -dx.
  struct column {
    std::size_t mid, up, down;
  };
  std::vector<column> cols;
  const auto site = [&](std::int64_t kx, std::int64_t ky) {
    return static_cast<std::size_t>(blk.site[static_cast<std::size_t>(blk.site_index({kx, ky}))]);
  };
  for (std::int64_t kx = 0; kx < blk.cells[0]; ++kx) {
    const std::size_t i = site(kx, row0);
    cols.push_back({i, site(kx, row0 + 1), site(kx, row0 - 1)});
    if (std::abs(blk.particles.x[i][0]) < a0)
      blk.particles.state[i] = static_cast<std::uint8_t>(particle_state::water);
  }
  ten far;
  far << -prm.sigma_H, 0, 0, -prm.sigma_h;
  const auto kernel = typename Config::kernel(h);
  const int layers = static_cast<int>(std::ceil(kernel.support() / dx));
  auto layer = scene::add_stress_layer(blk, scene::all_sides, layers, far);
  auto pol = damped_plate_policies<Config>(blk, kernel, mat, layer, far,
                                           -nu * (prm.sigma_H + prm.sigma_h), prm.cfl, b);
  for (std::size_t i = 0; i < blk.particles.n_real; ++i)
    if (blk.particles.state[i] != static_cast<std::uint8_t>(particle_state::intact))
      pol.contact.set_crack_plane(blk.particles.n_real, i, vec(0, 1));

  kgd_result res;
  res.dx = dx;
  res.half_width = b;
  res.plane_strain_modulus = ep;
  res.period = 2 * b / mat.s_wave_speed();
  const double notch_compliance = 2 * pi * a0 * a0 / ep;  // Sneddon, m^2/Pa
  auto& fl = pol.fluid_loading;
  fl.balance_steps = 0;
  fl.bulk_modulus = prm.bulk_modulus;
  if constexpr (requires { fl.source_particle; }) {
    // Cubic-law flow (loading/cubic_law_loading.hpp): the pump feeds the notch's centre; the
    // residual aperture is the only volume before the notch opens.
    std::size_t centre = cols.front().mid;
    for (const column& k : cols)
      if (std::abs(blk.particles.x[k.mid][0]) < std::abs(blk.particles.x[centre][0]))
        centre = k.mid;
    fl.source_particle = static_cast<std::int64_t>(centre);
    fl.viscosity = prm.viscosity;
    fl.min_aperture = prm.min_aperture;
  } else {
    fl.initial_volume = prm.notch_volume_fraction * notch_compliance * 1e6;
  }
  const bool constant_rate = prm.injection_rate > 0;
  res.breakdown_rate =
      constant_rate ? prm.injection_rate : notch_compliance * prm.breakdown_rate / res.period;
  if (constant_rate) res.growth_rate = prm.injection_rate;
  fl.injection_rate = res.breakdown_rate;
  configure(pol);
  fl.validate();

  // The boundary particles' positions and the per-Pa Westergaard field (window), refreshed when
  // the crack's extent changes.
  std::vector<vec> xg;
  for (std::size_t k = 0; k < blk.particles.boundary_count(); ++k)
    xg.push_back(blk.particles.x[blk.particles.n_real + k]);
  std::vector<ten> per_pa(xg.size(), ten::Zero());
  double window_l = -1, window_c = 0;

  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);
  res.particles = s.particles().n_real;
  const double band = 1.5 * dx;
  // The crack's extent on the line: the failed (not intact) real particles with |y0| < 1.5 dx.
  const auto extent = [&](double& l, double& c) {
    const auto& ps = s.particles();
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      if (ps.state[i] == static_cast<std::uint8_t>(particle_state::intact)) continue;
      if (std::abs(ps.x0[i][1]) >= band) continue;
      lo = std::min(lo, ps.x0[i][0]), hi = std::max(hi, ps.x0[i][0]);
    }
    l = hi >= lo ? (hi - lo + dx) / 2 : 0;
    c = hi >= lo ? (hi + lo) / 2 : 0;
  };
  double l = a0, c = 0;
  std::size_t seen = 0, failed = 0;
  double end_time =
      constant_rate ? prm.max_growth_periods * res.period : std::numeric_limits<double>::max();
  // No breakdown within 400 periods (400 breakdown_rate of net pressure on the notch): stop.
  const double breakdown_limit = 400 * res.period;
  kgd_sample last{};  // the state after the previous step
  const auto sample = [&](bool critical) {
    const auto& fv = s.policy().fluid_loading;
    const auto& ps = s.particles();
    double rows = 0;
    for (const column& k : cols)
      if (ps.state[k.mid] != static_cast<std::uint8_t>(particle_state::intact))
        rows += (ps.x[k.up][1] - ps.x0[k.up][1]) - (ps.x[k.down][1] - ps.x0[k.down][1]);
    return kgd_sample{s.time(),
                      fv.pressure(),
                      fv.injected_volume(),
                      fv.network_volume(),
                      fv.network().opening,
                      rows * dx,
                      l,
                      c,
                      bulk_modulus_of(fv),
                      failed,
                      critical};
  };
  last = sample(false);
  while (true) {
    if (prm.window) {
      if (l != window_l || c != window_c) {
        for (std::size_t k = 0; k < xg.size(); ++k) {
          const auto w = analytic::westergaard(1.0, l, nu, xg[k][0] - c, xg[k][1]);
          per_pa[k] << w.xx, w.xy, w.xy, w.yy;
        }
        window_l = l, window_c = c;
      }
      const double net = std::max(0.0, s.water_pressure() - prm.sigma_h);
      auto& lay = s.policy().boundary;
      lay.sigma_particle.resize(xg.size());
      for (std::size_t k = 0; k < xg.size(); ++k) lay.sigma_particle[k] = far + net * per_pa[k];
    }
    s.step();
    const auto& ev = s.events();
    bool grew = false, first = false;
    for (std::size_t k = seen; k < ev.size(); ++k) {
      if (ev[k].kind == event_kind::wetted) continue;
      grew = true;
      ++failed;
      if (ev[k].kind == event_kind::tensile_failure)
        ++res.tensile;
      else
        ++res.shear;
      if (!res.broke) {
        res.broke = first = true;
        res.breakdown_pressure = ev[k].pressure;
        res.breakdown_time = ev[k].time;
        res.breakdown_step = ev[k].step;
        const vec x0 = s.particles().x0[std::size_t(ev[k].particle)];
        res.breakdown_x = x0[0], res.breakdown_y = x0[1];
      }
    }
    seen = ev.size();
    if (grew) {
      last.critical = true;
      res.history.push_back(last);
      extent(l, c);
      if (first) {
        res.toughness = (res.breakdown_pressure - prm.sigma_h) * std::sqrt(pi * a0);
        auto& live = s.policy().fluid_loading;
        res.breakdown_opening = live.network().opening;
        if (!constant_rate) {
          // The closed form's volume at l_final, with the fluid's compression at the breakdown
          // state (M / V = exp(p / K)), pumped over growth_periods.
          const double v_final = 2 * std::sqrt(pi) * std::pow(l_final, 1.5) * res.toughness / ep;
          const double k = bulk_modulus_of(live);
          const double squeeze = k > 0 ? std::exp(res.breakdown_pressure / k) : 1;
          res.growth_rate = std::max(0.0, (v_final - res.breakdown_opening) * squeeze) /
                            (prm.growth_periods * res.period);
          live.injection_rate = res.growth_rate;
          end_time = s.time() + prm.max_growth_periods * res.period;
        }
      }
    }
    const bool done =
        l >= l_final || s.time() >= end_time || (!res.broke && s.time() >= breakdown_limit);
    last = sample(false);
    if (s.step_count() % prm.sample_every == 0 || grew || done) res.history.push_back(last);
    if (done) break;
  }
  res.steps = s.step_count();
  res.failures = failed;
  res.final_half_length = l;
  const auto& ps = s.particles();
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    if (ps.state[i] == static_cast<std::uint8_t>(particle_state::intact)) continue;
    const double y = std::abs(ps.x0[i][1]);
    res.max_offset = std::max(res.max_offset, y);
    if (y >= band) ++res.off_line;
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

/// The growth against the closed forms over a set of its critical states (kgd_sample::critical:
/// the crack of length l at the pressure at which its tip fails), l > a0 (the breakdown state
/// itself is p = p_b, K = K_eff by definition; it is left out of the fits too: they measure the
/// growth law, and a grown tip fails at a lower toughness than the notch's, test_kgd.cpp).
struct kgd_comparison {
  std::size_t points = 0;  ///< critical states with l > a0
  /// l / l(V), l(V) = (E' V / (2 sqrt(pi) K_eff))^{2/3}: mean, largest |ratio - 1| and the
  /// ratio at the last state; V the fluid model's opening (kgd_sample::opening) or the rows'
  /// (kgd_sample::row_opening).
  double length_mean = 0, length_error = 0, length_last = 0;
  double length_mean_rows = 0, length_error_rows = 0, length_last_rows = 0;
  /// (p - sigma_h) / (K_eff / sqrt(pi l)): mean, largest |ratio - 1|, last, and the relative
  /// standard deviation (the toughness the growth shows, pressure_mean K_eff, is constant when
  /// it is small).
  double pressure_mean = 0, pressure_error = 0, pressure_last = 0, pressure_spread = 0;
  /// Least-squares exponents: l against V (2/3; model's and rows' V), l against t - t_s (2/3;
  /// t_s where the straight line fitted to the model's V(t) crosses 0) and the net pressure
  /// against l (-1/2).
  double exponent_volume = 0, exponent_volume_rows = 0, exponent_time = 0, exponent_pressure = 0;
  double time_shift = 0;  ///< t_s, s
};

struct kgd_analysis {
  kgd_comparison all;  ///< every critical state
  /// The quasi-static ones: the growth comes in bursts (a failed particle's stress is released
  /// at once, and the wave overloads the next), so these are the critical states that follow
  /// `quiet` periods without a failure: a crack at rest whose tip fails under the slow pump.
  kgd_comparison quiet;
  /// The notch at breakdown: its opening over Sneddon's, 2 pi a0^2 (p_b - sigma_h) / E', from
  /// the fluid model's measure and from the rows.
  double breakdown_volume = 0, breakdown_volume_rows = 0;
};

namespace detail {

/// The least-squares slope of y against x (and its intercept).
inline double kgd_slope(const std::vector<double>& x, const std::vector<double>& y,
                        double* intercept = nullptr) {
  const double n = double(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double m = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  if (intercept) *intercept = (sy - m * sx) / n;
  return m;
}

inline kgd_comparison kgd_compare(const std::vector<kgd_sample>& pts, double a0, double sigma_h,
                                  double k, double ep) {
  kgd_comparison a;
  std::vector<double> lv, lr, ll, lp, t, v;
  for (const kgd_sample& h : pts) {
    if (!(h.half_length > a0 * (1 + 1e-9))) continue;
    lv.push_back(std::log(h.opening)), ll.push_back(std::log(h.half_length));
    lr.push_back(std::log(std::max(h.row_opening, 1e-300)));
    lp.push_back(std::log(h.pressure - sigma_h)), t.push_back(h.t), v.push_back(h.opening);
    ++a.points;
    const double rl = h.half_length / kgd_half_length(h.opening, k, ep);
    const double rr = h.half_length / kgd_half_length(h.row_opening, k, ep);
    const double rp = (h.pressure - sigma_h) / kgd_net_pressure(h.half_length, k);
    a.length_error = std::max(a.length_error, std::abs(rl - 1));
    a.length_error_rows = std::max(a.length_error_rows, std::abs(rr - 1));
    a.pressure_error = std::max(a.pressure_error, std::abs(rp - 1));
    a.length_mean += rl, a.length_mean_rows += rr, a.pressure_mean += rp;
    a.pressure_spread += rp * rp;
    a.length_last = rl, a.length_last_rows = rr, a.pressure_last = rp;
  }
  if (a.points == 0) return a;
  const double n = double(a.points);
  a.length_mean /= n, a.length_mean_rows /= n, a.pressure_mean /= n;
  const double m = a.pressure_mean;
  a.pressure_spread = std::sqrt(std::max(0.0, a.pressure_spread / n - m * m)) / m;
  if (a.points < 3) return a;
  a.exponent_volume = kgd_slope(lv, ll);
  a.exponent_volume_rows = kgd_slope(lr, ll);
  a.exponent_pressure = kgd_slope(ll, lp);
  double v0 = 0;
  const double q = kgd_slope(t, v, &v0);
  a.time_shift = -v0 / q;
  std::vector<double> lt, l2;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > a.time_shift) lt.push_back(std::log(t[i] - a.time_shift)), l2.push_back(ll[i]);
  if (lt.size() >= 3) a.exponent_time = kgd_slope(lt, l2);
  return a;
}

}  // namespace detail

/// The run's critical states (from the breakdown on) against the closed forms; `quiet` in
/// periods of the plate (kgd_result::period).
[[nodiscard]] inline kgd_analysis analyse_kgd(const kgd_result& r, const kgd_parameters& prm,
                                              double quiet = 0.25) {
  kgd_analysis a;
  const double a0 = prm.notch_half_length, k = r.toughness, ep = r.plane_strain_modulus;
  if (!(k > 0)) return a;
  std::vector<kgd_sample> all, calm;
  double last = -std::numeric_limits<double>::max();
  for (const kgd_sample& h : r.history) {
    if (!h.critical || !(h.opening > 0) || !(h.pressure > prm.sigma_h)) continue;
    all.push_back(h);
    if (h.t - last > quiet * r.period) calm.push_back(h);
    last = h.t;
    if (all.size() == 1) {
      const double sneddon = 2 * 3.14159265358979323846 * a0 * a0 / ep * (h.pressure - prm.sigma_h);
      a.breakdown_volume = h.opening / sneddon;
      a.breakdown_volume_rows = h.row_opening / sneddon;
    }
  }
  a.all = detail::kgd_compare(all, a0, prm.sigma_h, k, ep);
  a.quiet = detail::kgd_compare(calm, a0, prm.sigma_h, k, ep);
  return a;
}

}  // namespace iksph::cases
