// The Renshaw-Pollard crossing case (examples/renshaw_pollard.cpp, tests/validation/
// test_renshaw_pollard.cpp): does a hydraulic fracture cross a frictional natural fracture at 90
// deg? The set-up of issue #16's Renshaw-Pollard acceptance, run with presets::hydrofrac (Coulomb
// contact, moving ghosts with shielding) and the NF as a cohesionless weak plane (c = T = 0,
// friction mu):
//   - a square plate of side L = 0.2 m (--size; --cells particles across), sigma_h = 2 MPa normal
//     to the HF (along y),
//     sigma_H parallel to it (along x), in situ from step 0, damped (critical for the plate's
//     first mode) so that the run is quasi-static;
//   - a 2-row water slit from x = -0.4 L to x = -dx (the HF), its tip touching a vertical NF
//     (x = 0, |y| < 0.4 L, two particle columns; --angle turns it about the intersection);
//   - rock: the Rankine criterion, T0 = 3 MPa; dry (no water particle discrimination): the
//     water stays in the slit, its pressure ramped from 2 MPa at 500 Pa/step.
// Renshaw and Pollard's criterion is an order of events: the HF crosses when the far side of the
// NF re-initiates before the NF slips at the re-initiation point. So a run ends "crossed" at the
// first rock failure beyond the NF (x > 0) within 5 dx of the HF's line (cracks from the NF's
// tips are no crossing), and "arrested" at the first failure (slip or opening) of an NF
// particle farther than 2.5 dx from the HF's line (the rows at 0.5 and 1.5 dx touch the HF tip
// and fail at once), or when the pressure reaches --p-max without either. Renshaw and Pollard
// (1995) (../shared/HFNF.md Sect. 2): crossing when
// sigma_H / (T0 + sigma_h) > (0.35 + 0.35 / mu) / 1.06, i.e. sigma_H above 7.15, 4.40 and 3.30
// MPa for mu = 0.3, 0.6, 1.0.
//
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "iksph/base/material.hpp"
#include "iksph/contact/coulomb.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/loading/discrimination.hpp"
#include "iksph/presets/hydrofrac.hpp"
#include "iksph/scene/contact_planes.hpp"
#include "iksph/scene/hfnf_model.hpp"

namespace iksph::examples {

// presets::hydrofrac with the Rankine rock and a dry crack (no discrimination).
struct rp_config : iksph::presets::hydrofrac<2> {
  using fracture = iksph::rankine<>;
  using discrimination = iksph::no_discrimination;
};

/// What a run decided.
struct rp_outcome {
  bool crossed = false;  ///< a rock failure beyond the NF came first
  bool in_situ = false;  ///< the NF failed before the water loaded it (critically stressed)
  double pressure = 0;   ///< Pa, at the deciding event (or the last pressure reached)
  int nf_failures = 0;   ///< NF particles failed (slip or opening) up to the outcome
  double nf_extent = 0;  ///< largest distance of those from the HF's line, dx
};

/// The set-up (the file comment); SI units except where named.
struct rp_options {
  double sigma_H = 4.4e6;  ///< Pa, parallel to the HF
  double mu = 0.6;         ///< NF friction coefficient
  int cells = 100;         ///< particles across the plate
  double p_max = 8e6;      ///< Pa: no outcome by then counts as arrested
  double angle = 90;       ///< deg between the NF and the HF
  double size = 0.2;       ///< m, the plate's side L (HF 0.4 L, NF 0.8 L long)
  bool thin = false;       ///< one NF column (the slit ending against it), else two
  bool one_row = false;    ///< a one-row HF, else two rows
  double gap = 1;          ///< dx from the slit's end to the NF's line (two columns)
};

inline constexpr double rp_sigma_h = 2e6, rp_tensile = 3e6;

/// Renshaw and Pollard's critical sigma_H at 90 deg for this set-up, Pa.
inline double renshaw_pollard_critical(double mu) {
  return (rp_tensile + rp_sigma_h) * (0.35 + 0.35 / mu) / 1.06;
}

/// Runs one set-up until its outcome.
inline rp_outcome run_renshaw_pollard(const rp_options& o) {
  const double sigma_H = o.sigma_H, mu = o.mu, p_max = o.p_max, angle = o.angle;
  const int cells = o.cells;
  const bool thin = o.thin, one_row = o.one_row;
  const double half = o.size / 2, dx = 2 * half / cells, h = 1.3 * dx;
  const auto mat = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);
  const rp_config::kernel kernel(h);
  const rp_config::eos eos({mat.density, mat.bulk_modulus()});
  iksph::scene::hfnf_model<> m;
  m.plate = {vector_t<double, 2>(-half, -half), vector_t<double, 2>(half, half)};
  m.dx = dx;
  m.density = mat.density;
  // Two NF columns (x = 0 between them) and the slit ending next to them; or, thin, one column
  // (the NF at x = dx / 2, on it) and the slit ending against it.
  const double nf_x = thin ? dx / 2 : 0, hf_end = thin ? -dx / 2 : -o.gap * dx;
  // The HF's line: y = 0 marks two particle rows, y = dx / 2 one (a sharper tip).
  const double hf_y = one_row ? dx / 2 : 0;
  m.network.hydraulic.push_back(
      {vector_t<double, 2>(-0.8 * half, hf_y), vector_t<double, 2>(hf_end, hf_y)});
  const double th = angle * 3.14159265358979 / 180;
  const vector_t<double, 2> dir(std::cos(th), std::sin(th)), normal(std::sin(th), -std::cos(th)),
      c(nf_x, hf_y);
  m.network.natural.push_back(
      {vector_t<double, 2>(c - 0.8 * half * dir), vector_t<double, 2>(c + 0.8 * half * dir)});
  m.sigma_x = sigma_H, m.sigma_y = rp_sigma_h;
  m.support = kernel.support();
  m.poisson = mat.poisson;
  auto sc = iksph::scene::build_hfnf(m, eos);
  iksph::stepper<rp_config>::policies pol{kernel, eos, rp_config::stress_model(mat.shear_modulus()),
                                          rp_config::integrator(0.2)};
  pol.boundary = sc.boundary;
  pol.fracture = rp_config::fracture(rp_tensile);
  pol.fluid_loading.schedule.balance_steps = 10;
  pol.fluid_loading.schedule.initial_pressure = rp_sigma_h;
  pol.fluid_loading.schedule.rate = 500;
  iksph::scene::assign_contact_planes(
      pol.contact, sc, {{iksph::scene::natural_fracture_model::weak_plane, 0, mu, 0}});
  // Critical damping of the plate's first mode (P wave speed about 2.7 km/s).
  pol.integrator.set_damping(2 * 3.14159265358979 * 1700 / (2 * half));
  const auto marks = sc.marks;
  const auto x0 = sc.x0;
  iksph::stepper<rp_config> s(std::move(sc.particles), pol);
  rp_outcome out;
  std::size_t seen = 0;
  while (s.water_pressure() < p_max) {
    s.run(20);
    const auto& ev = s.events();
    for (; seen < ev.size(); ++seen) {
      const auto& e = ev[seen];
      if (e.kind == iksph::event_kind::wetted) continue;
      const auto& p = x0[e.particle];
      if (marks.kind[e.particle] == iksph::scene::mark_kind::natural) {
        ++out.nf_failures;
        out.nf_extent = std::max(out.nf_extent, std::abs(p[1] - hf_y) / dx);
        if (std::abs(p[1] - hf_y) > 2.5 * dx) {
          out.pressure = e.pressure;
          out.in_situ = e.pressure < rp_sigma_h;
          return out;
        }
      } else if (marks.kind[e.particle] == iksph::scene::mark_kind::none &&
                 (p - c).dot(normal) > 0 && std::abs(p[1] - hf_y) < 5 * dx) {
        out.crossed = true;
        out.pressure = e.pressure;
        return out;
      }
    }
  }
  out.pressure = s.water_pressure();
  return out;
}

/// A bisection of the critical sigma_H in [lo, hi] (Pa) in `steps` halvings; each run is
/// handed to `report(sigma_H, outcome)`. Returns {lo, hi} at the end, or {-1, -1} when lo does
/// not arrest or hi does not cross.
template <class Report>
std::pair<double, double> bisect_renshaw_pollard(rp_options o, double lo, double hi, int steps,
                                                 Report&& report) {
  for (const double x : {lo, hi}) {
    o.sigma_H = x;
    const auto r = run_renshaw_pollard(o);
    report(x, r);
    if (r.crossed != (x == hi)) return {-1, -1};
  }
  for (int k = 0; k < steps; ++k) {
    o.sigma_H = (lo + hi) / 2;
    const auto r = run_renshaw_pollard(o);
    report(o.sigma_H, r);
    (r.crossed ? hi : lo) = o.sigma_H;
  }
  return {lo, hi};
}

}  // namespace iksph::examples
