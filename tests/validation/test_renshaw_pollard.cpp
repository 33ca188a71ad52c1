// Crossing of a frictional natural fracture by a hydraulic fracture (issue #16, Renshaw and
// Pollard 1995; Gu and Weng 2010): presets::hydrofrac with Rankine rock, T0 = 3 MPa, sigma_h =
// 2 MPa normal to the HF, a cohesionless weak-plane NF (examples/cases/renshaw_pollard_case.hpp).
// Both cases are label slow (about 3 min and 40 s on one core).
//
// What they assert is what the model gets right today: the critical sigma_H rises as the
// friction falls, and an NF at 45 deg (mu 0.6) arrests the HF. The acceptance of issue #16 asks
// for more, the critical sigma_H within 25% of Renshaw-Pollard's 7.15, 4.40, 3.30 MPa, and the
// model does not reach it (measured 3.53, 2.97, 2.41 MPa: -51%, -33%, -27%; docs/contact.md,
// "Crossing"): the figures are printed, and the target stays open.
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "cases/renshaw_pollard_case.hpp"

namespace {

namespace ex = iksph::examples;

}  // namespace

TEST_CASE("Renshaw-Pollard at 90 deg: the critical sigma_H rises as the NF friction falls",
          "[contact][crossing][slow]") {
  ex::rp_options o;  // 100 particles across the 0.2 m plate, two NF columns, two HF rows
  double crit[3] = {0, 0, 0};
  const double mus[3] = {0.3, 0.6, 1.0};
  for (int k = 0; k < 3; ++k) {
    o.mu = mus[k];
    // 4 halvings of [1, 10] MPa: brackets 0.56 MPa wide.
    const auto [lo, hi] =
        ex::bisect_renshaw_pollard(o, 1e6, 10e6, 4, [&](double s, const ex::rp_outcome& r) {
          std::printf("  mu %.1f sigma_H %.3f MPa: %s at p = %.3f MPa\n", mus[k], s / 1e6,
                      r.crossed ? "crossed" : "arrested", r.pressure / 1e6);
        });
    INFO("mu " << mus[k] << ": sigma_H 1 MPa must arrest and 10 MPa cross");
    REQUIRE(lo > 0);
    crit[k] = (lo + hi) / 2;
    const double rp = ex::renshaw_pollard_critical(mus[k]);
    std::printf(
        "Renshaw-Pollard, mu %.1f: critical sigma_H %.3f MPa (in [%.3f, %.3f]); "
        "Renshaw-Pollard %.3f MPa: %+.1f%% (target 25%%: %s)\n",
        mus[k], crit[k] / 1e6, lo / 1e6, hi / 1e6, rp / 1e6, 100 * (crit[k] / rp - 1),
        std::abs(crit[k] / rp - 1) <= 0.25 ? "met" : "NOT met");
  }
  // Renshaw-Pollard: 7.15 > 4.40 > 3.30 MPa. The brackets must not overlap.
  CHECK(crit[0] > crit[1] + 0.25e6);
  CHECK(crit[1] > crit[2] + 0.25e6);
}

TEST_CASE("an NF at 45 deg with mu 0.6 arrests the HF (Gu and Weng: no crossing below 58 deg)",
          "[contact][crossing][slow]") {
  ex::rp_options o;
  o.angle = 45, o.mu = 0.6;
  for (const double s : {4e6, 6e6, 8e6}) {
    o.sigma_H = s;
    const auto r = ex::run_renshaw_pollard(o);
    std::printf("45 deg, sigma_H %.1f MPa: %s at p = %.3f MPa\n", s / 1e6,
                r.crossed ? "crossed" : "arrested", r.pressure / 1e6);
    INFO("sigma_H " << s / 1e6 << " MPa");
    CHECK_FALSE(r.crossed);
    CHECK_FALSE(r.in_situ);
  }
  // Above 8 MPa the NF is critically stressed in situ: tau / sigma_n = (sigma_H - sigma_h) /
  // (sigma_H + sigma_h) at 45 deg, 0.667 > 0.6 at 10 MPa. It slips before the water loads it.
  o.sigma_H = 10e6;
  const auto r = ex::run_renshaw_pollard(o);
  CHECK_FALSE(r.crossed);
  CHECK(r.in_situ);
}
