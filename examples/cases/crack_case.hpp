// Verification case of the paper (Sect. 6.1): a central crack filled with pressurised water
// particles, compared with the Westergaard stress field and Sneddon's opening.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "iksph/analytic/crack.hpp"
#include "iksph/base/material.hpp"
#include "iksph/base/state.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/scene/block.hpp"

#include "relax.hpp"

namespace iksph::cases {

/// Parameters of the pressurised-crack case. Confining stresses are
/// compression-positive magnitudes (geomechanics convention); the code is
/// tension positive. Defaults: the paper's rock and load (p = 1 MPa inside a
/// 0.1 m crack, 1 MPa confining on the left and right sides).
struct crack_parameters {
  double young = 17e9, poisson = 0.14, density = 2600;  ///< the paper's rock
  double half_length = 0.05;  ///< crack half-length a (crack on |x| < a, y = 0), m
  double half_width = 0.2;    ///< plate half width b (plate 2b x (2b + dx)), m
  double pressure = 1e6;      ///< water pressure p in the crack, Pa
  double sx = 1e6;            ///< confining stress along x (left/right sides), Pa, compression +
  double sy = 0;              ///< confining stress along y (normal to the crack), Pa, compression +
  int cells_per_half_length = 10;  ///< a / dx, integer in [2, 64]
  double h_over_dx = 1.3;          ///< smoothing length / spacing
  double cfl = 0.3;
  double settle_tolerance = 1e-4;  ///< stop when the largest stress change per check < tol * dp
  std::size_t max_steps = 20000;
  std::size_t check_every = 100;
  double tip_exclusion = 0.3;  ///< radius of the discs left out around each tip, in units of a
  double box = 2;              ///< the stress metric covers |x|, |y| <= box * a

  /// Throws std::invalid_argument naming the field and its allowed range.
  void validate() const {
    auto positive = [](double v, const char* field, const char* unit) {
      if (!(v > 0) || !std::isfinite(v))
        throw std::invalid_argument(std::string("crack_parameters: '") + field +
                                    "' must be finite and > 0 " + unit);
    };
    positive(young, "young", "Pa");
    positive(density, "density", "kg/m^3");
    positive(half_length, "half_length", "m");
    positive(h_over_dx, "h_over_dx", "");
    if (!(poisson > -1 && poisson < 0.5))
      throw std::invalid_argument("crack_parameters: 'poisson' must lie in (-1, 0.5)");
    if (cells_per_half_length < 2 || cells_per_half_length > 64)
      throw std::invalid_argument(
          "crack_parameters: 'cells_per_half_length' must be an integer in [2, 64]");
    const double dx = half_length / cells_per_half_length;
    const double nb = half_width / dx;
    if (!(half_width >= (box + 1) * half_length) || std::abs(nb - std::round(nb)) > 1e-9 * nb)
      throw std::invalid_argument(
          "crack_parameters: 'half_width' must be a whole number of dx = half_length / "
          "cells_per_half_length and >= (box + 1) * half_length");
    if (!std::isfinite(pressure) || !std::isfinite(sx) || !std::isfinite(sy) || sx < 0 || sy < 0 ||
        !(pressure - sy > 0))
      throw std::invalid_argument(
          "crack_parameters: 'sx', 'sy' must be finite and >= 0 Pa and 'pressure' must exceed "
          "'sy' (net pressure dp = pressure - sy > 0)");
    if (!(tip_exclusion >= 0 && tip_exclusion < 1))
      throw std::invalid_argument("crack_parameters: 'tip_exclusion' must lie in [0, 1)");
    if (!(box > 1) || !std::isfinite(box))
      throw std::invalid_argument("crack_parameters: 'box' must be finite and > 1");
    if (check_every < 1 || max_steps < check_every)
      throw std::invalid_argument(
          "crack_parameters: 'check_every' must be >= 1 and 'max_steps' >= 'check_every'");
  }
};

/// One solid particle of the stress metric: reference position, SPH and
/// closed-form maximum in-plane principal stress (Pa, tension positive).
struct crack_stress_sample {
  double x, y, s1, s1_exact;
};

/// One column of the crack: reference x, displacement jump u_y(above) - u_y(below) of the solid
/// particles on the rows y = +-dx, Sneddon's w(x) and the exact jump of the Westergaard field at
/// y = +-dx (m).
struct crack_opening_sample {
  double x, jump, sneddon, exact_rows;
};

/// Errors, samples and cost of one run.
struct crack_result {
  double dx = 0;
  /// Relative L2 error of the maximum in-plane principal stress over solid
  /// particles with |x|, |y| <= box a, leaving out discs of radius
  /// max(tip_exclusion a, 2 dx) around the tips and the rows |y| = dx next
  /// to the crack (|x| < a).
  double error_s1 = 0;
  /// The same on a region fixed in units of a (for orders of convergence):
  /// the strip |y| < 0.2 a along |x| < a is left out instead of the first rows.
  double error_s1_fixed = 0;
  /// Relative L2 error of (sigma_xx, sigma_yy, sigma_xy) on the error_s1 region.
  double error_tensor = 0;
  /// Relative L2 error of the jump across the crack against Sneddon's w(x), |x| < 0.8 a.
  double error_opening = 0;
  /// The same against the exact jump at y = +-dx (the rows sit dx off the crack line).
  double error_opening_rows = 0;
  /// Mean of jump / Sneddon over the two columns next to x = 0 (1 for a fully open crack).
  double opening_ratio_centre = 0;
  std::size_t particles = 0, water = 0, steps = 0, failures = 0;
  bool settled = false;    ///< the stress change fell below the tolerance before max_steps
  double last_change = 0;  ///< largest stress change over the last check, Pa
  double seconds = 0;
  std::vector<crack_stress_sample> stresses;
  std::vector<crack_opening_sample> opening;
};

namespace detail {

/// u_y of the Westergaard field of a crack |x| < a loaded by face pressure dp
/// only (zero at infinity; plane strain), m. With Z = dp z / s and
/// Zbar = dp s, s = sqrt(z - a) sqrt(z + a): 2 G u_y = (kappa + 1)/2 Im Zbar -
/// y Re Z for the biaxial part, plus the uniform -dp I part, eps_yy y.
inline double westergaard_uy(double E, double nu, double dp, double a, double x, double y) {
  using C = std::complex<double>;
  const C z(x, y);
  const C s = std::sqrt(z - a) * std::sqrt(z + a);
  const C zf = dp * z / s;
  const double g = E / (2 * (1 + nu)), kappa = 3 - 4 * nu;
  const double eps_yy = -dp * (1 + nu) * (1 - 2 * nu) / E;
  return ((kappa + 1) / 2 * (dp * s).imag() - y * zf.real()) / (2 * g) + eps_yy * y;
}

/// Largest in-plane principal value of a symmetric 2x2 tensor.
inline double max_principal(double xx, double yy, double xy) {
  return (xx + yy) / 2 + std::hypot((xx - yy) / 2, xy);
}

}  // namespace detail

/// Builds a plate 2b wide in x and 2b + dx in y on a lattice with a particle
/// row on y = 0, marks the particles of that row with |x| < a as water (2a /
/// dx particles, so the band represents exactly the crack length), starts
/// from the remote stress (-sx, -sy), and holds the plate with a stress layer
/// whose particles carry the exact field (Westergaard for dp = p - sy plus
/// the remote stress), so the finite plate has the infinite-plate solution
/// and only the SPH error is measured. Dynamic relaxation (damping of the
/// integrator) runs until the stresses stop changing, or max_steps.
///
/// `Config` must use iksph::stress_layer<2> as its boundary and a
/// fluid_loading with a `schedule` (two_phase_loading): the water pressure is
/// held at p from step 0. Its fracture criterion should be `no_fracture` (or
/// one that cannot fire at these loads; result.failures counts failures);
/// its pair rule is what the case compares. `configure(policies&)` may
/// adjust the policies (e.g. a pair rule's parameter) before the run.
template <class Config, class Configure = void (*)(typename stepper<Config>::policies&)>
crack_result run_crack(
    const crack_parameters& prm, Configure configure = [](typename stepper<Config>::policies&) {}) {
  static_assert(Config::dimension == 2, "run_crack: Config::dimension must be 2");
  using st = stepper<Config>;
  static_assert(
      requires(typename st::policies p) { p.fluid_loading.schedule; },
      "run_crack: Config::fluid_loading must have a loading schedule "
      "(iksph::two_phase_loading)");
  using vec = vector_t<double, 2>;
  using ten = tensor_t<double, 2>;
  prm.validate();
  const auto mat = elastic_material<>::from_young(prm.young, prm.poisson, prm.density);
  const double a = prm.half_length, b = prm.half_width, nu = prm.poisson;
  const double dx = a / prm.cells_per_half_length, h = prm.h_over_dx * dx;
  const double dp = prm.pressure - prm.sy;
  // x sites at (k + 1/2) dx - b (none on x = +-a), y sites at k dx - b (a row on y = 0).
  auto blk = scene::make_block<2>({vec(-b, -b - dx / 2), vec(b, b + dx / 2)}, dx, mat.density);
  const std::int64_t row0 = blk.cells[1] / 2;  // the y = 0 row
  auto site = [&](std::int64_t kx, std::int64_t ky) {
    return blk.site[static_cast<std::size_t>(blk.site_index({kx, ky}))];
  };
  std::vector<std::int64_t> columns;  // x lattice indices of the crack
  for (std::int64_t kx = 0; kx < blk.cells[0]; ++kx) {
    const std::int64_t i = site(kx, row0);
    if (std::abs(blk.particles.x[static_cast<std::size_t>(i)][0]) < a) {
      blk.particles.state[static_cast<std::size_t>(i)] =
          static_cast<std::uint8_t>(particle_state::water);
      columns.push_back(kx);
    }
  }
  ten far;
  far << -prm.sx, 0, 0, -prm.sy;
  auto exact = [&](double x, double y) {
    const auto w = analytic::westergaard(dp, a, nu, x, y);
    ten s;
    s << w.xx, w.xy, w.xy, w.yy;
    return ten(s + far);
  };
  const auto kernel = typename Config::kernel(h);
  const int layers = static_cast<int>(std::ceil(kernel.support() / dx));
  auto layer = scene::add_stress_layer(blk, scene::all_sides, layers, far);
  for (std::size_t k = 0; k < blk.particles.boundary_count(); ++k) {
    const vec& xg = blk.particles.x[blk.particles.n_real + k];
    layer.sigma_particle.push_back(exact(xg[0], xg[1]));
  }
  const typename Config::eos eos(mat.bulk_modulus(), mat.density);
  scene::set_uniform_stress(blk.particles, eos, far, -nu * (prm.sx + prm.sy));

  typename st::policies pol{kernel, eos, typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(prm.cfl)};
  pol.boundary = layer;
  pol.fluid_loading.schedule.balance_steps = 0;
  pol.fluid_loading.schedule.rate = 0;
  pol.fluid_loading.schedule.initial_pressure = prm.pressure;
  pol.fluid_loading.schedule.max_pressure = prm.pressure;
  // Dynamic relaxation: damping near critical for the lowest mode of the plate.
  pol.integrator.set_damping(2 * 3.14159265358979 * mat.s_wave_speed() / (2 * b));
  // With contact (contact/concept.hpp) the water band is a crack along x.
  if constexpr (contact_t<Config>::enabled)
    for (std::size_t i = 0; i < blk.particles.n_real; ++i)
      if (blk.particles.state[i] != static_cast<std::uint8_t>(particle_state::intact))
        pol.contact.set_crack_plane(blk.particles.n_real, i, vec(0, 1));
  configure(pol);

  crack_result res;
  res.dx = dx;
  res.water = columns.size();
  const auto t0 = std::chrono::steady_clock::now();
  st s(std::move(blk.particles), pol);
  res.particles = s.particles().n_real;
  const auto relax =
      relax_until_settled(s, prm.check_every, prm.max_steps, prm.settle_tolerance * dp);
  res.settled = relax.settled;
  res.last_change = relax.last_change;
  res.steps = s.step_count();
  res.failures = s.events().size();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // (1) Maximum in-plane principal stress against Westergaard + remote.
  const auto& ps = s.particles();
  const double r_tip = std::max(prm.tip_exclusion * a, 2 * dx);
  double n1 = 0, d1 = 0, nf = 0, df = 0, nt = 0, dt = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    if (ps.state[i] != static_cast<std::uint8_t>(particle_state::intact)) continue;
    const double x = ps.x0[i][0], y = ps.x0[i][1];
    if (std::abs(x) > prm.box * a || std::abs(y) > prm.box * a) continue;
    const double dtip = std::min(std::hypot(x - a, y), std::hypot(x + a, y));
    const ten sg = ps.stress(i), ex = exact(x, y);
    const double s1 = detail::max_principal(sg(0, 0), sg(1, 1), sg(0, 1));
    const double s1e = detail::max_principal(ex(0, 0), ex(1, 1), ex(0, 1));
    if (dtip >= prm.tip_exclusion * a && !(std::abs(x) < a && std::abs(y) < 0.2 * a)) {
      nf += (s1 - s1e) * (s1 - s1e);
      df += s1e * s1e;
    }
    if (dtip < r_tip || (std::abs(x) < a && std::abs(y) < 1.5 * dx)) continue;
    res.stresses.push_back({x, y, s1, s1e});
    n1 += (s1 - s1e) * (s1 - s1e);
    d1 += s1e * s1e;
    nt += (sg - ex).squaredNorm();
    dt += ex.squaredNorm();
  }
  res.error_s1 = std::sqrt(n1 / d1);
  res.error_s1_fixed = std::sqrt(nf / df);
  res.error_tensor = std::sqrt(nt / dt);

  // (2) Opening: jump of u_y between the rows y = +-dx, column by column.
  double no = 0, dno = 0, nr = 0, dnr = 0, centre = 0;
  int ncentre = 0;
  for (const std::int64_t kx : columns) {
    const std::int64_t up = site(kx, row0 + 1), dn = site(kx, row0 - 1);
    const auto iu = static_cast<std::size_t>(up), id = static_cast<std::size_t>(dn);
    const double x = ps.x0[iu][0];
    const double jump = (ps.x[iu][1] - ps.x0[iu][1]) - (ps.x[id][1] - ps.x0[id][1]);
    const double w = analytic::sneddon_opening(prm.young, nu, dp, a, x);
    const double wr = detail::westergaard_uy(prm.young, nu, dp, a, x, ps.x0[iu][1]) -
                      detail::westergaard_uy(prm.young, nu, dp, a, x, ps.x0[id][1]);
    res.opening.push_back({x, jump, w, wr});
    if (std::abs(x) < dx) {
      centre += jump / w;
      ++ncentre;
    }
    if (std::abs(x) >= 0.8 * a) continue;
    no += (jump - w) * (jump - w);
    dno += w * w;
    nr += (jump - wr) * (jump - wr);
    dnr += wr * wr;
  }
  res.error_opening = std::sqrt(no / dno);
  res.error_opening_rows = std::sqrt(nr / dnr);
  res.opening_ratio_centre = ncentre ? centre / ncentre : 0;
  return res;
}

}  // namespace iksph::cases
