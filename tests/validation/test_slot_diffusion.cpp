// Pressure diffusion into a fixed-aperture slot (issue #17 acceptance; loading/lubrication.hpp):
// water at rest in a slot of aperture w, its mouth raised to p0 at t = 0, the rock rigid. The
// cubic law with the fluid's compressibility gives the diffusion equation
//     dp/dt = D d2p/ds2,  D = K_f w^2 / (12 mu_f),
// whose solution on the half-line is p(s, t) = p0 erfc(s / (2 sqrt(D t))).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/loading/lubrication.hpp"

namespace {

struct slot_error {
  double max_abs = 0;  ///< max |p - p_exact| / p0 over the nodes
  double l2 = 0;       ///< relative L2 over s <= 4 sqrt(D t)
  double inflow = 0, content = 0;
  double exact_inflow = 0;  ///< (w / K_f) p0 2 sqrt(D t / pi): the stored volume of the erfc field
};

/// A slot of water (K_f 2.2 GPa, mu 1 mPa s) of aperture 0.1 mm, 1.5 m long, nodes ds apart, the
/// mouth (node 0) held at p0 = 1 MPa; `steps` implicit steps to t = 2e-5 s (sqrt(D t) = 0.19 m).
slot_error run(double ds, int steps) {
  const double w = 1e-4, p0 = 1e6, t_end = 2e-5, length = 1.5;
  iksph::cubic_law_flow<double> f;
  f.validate();
  iksph::flow_graph<double> g;
  g.add_fixed_node(ds, w, p0);
  const auto n = static_cast<std::size_t>(std::lround(length / ds));
  for (std::size_t k = 1; k <= n; ++k) {
    g.add_node(ds, w);
    g.connect(k - 1, k, ds);
  }
  f.fill_from_pressure(g);  // full of water at p = 0
  const double m0 = f.total_content(g);
  slot_error err;
  for (int s = 0; s < steps; ++s) err.inflow += f.step(g, t_end / steps).inflow;
  err.content = f.total_content(g) - m0;
  const double d = f.bulk_modulus * w * w / (12 * f.viscosity);
  const double spread = std::sqrt(d * t_end);
  double num = 0, den = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    const double s = double(k) * ds, exact = p0 * std::erfc(s / (2 * spread));
    err.max_abs = std::max(err.max_abs, std::abs(g.pressure[k] - exact) / p0);
    if (s <= 4 * spread) num += std::pow(g.pressure[k] - exact, 2), den += exact * exact;
  }
  err.l2 = std::sqrt(num / den);
  err.exact_inflow = w / f.bulk_modulus * p0 * 2 * spread / std::sqrt(3.14159265358979323846);
  std::printf(
      "slot diffusion, ds = %.4g m (sqrt(D t) / ds = %.1f), %d steps: max |dp| / p0 = %.3g, "
      "relative L2 = %.3g; inflow %.6g m^2 (closed form %.6g, %+.2f%%) = content gained %.6g m^2\n",
      ds, spread / ds, steps, err.max_abs, err.l2, err.inflow, err.exact_inflow,
      100 * (err.inflow / err.exact_inflow - 1), err.content);
  return err;
}

}  // namespace

TEST_CASE("Cubic-law flow: pressure diffuses into a rigid slot as erfc", "[validation][flow]") {
  const auto coarse = run(0.02, 50), fine = run(0.01, 200);
  // Issue #17: within 5%. Measured: relative L2 3.95e-3 / 9.7e-4, max 2.8e-3 / 7.0e-4 of p0
  // (second order in ds, backward Euler first order in dt with dt quartered: 4x per halving).
  CHECK(coarse.l2 < 0.05);
  CHECK(fine.l2 < 0.05);
  CHECK(fine.l2 < 0.5 * coarse.l2);  // converging
  CHECK(fine.max_abs < 0.005);
  // The volume that entered against the erfc field's storage: measured -4.8% / -2.4% (the
  // half-cell at the mouth that the nodes do not store).
  CHECK(std::abs(fine.inflow / fine.exact_inflow - 1) < 0.05);
  // What came in at the mouth is what the slot holds (the content is exact to round-off).
  CHECK(fine.content == Approx(fine.inflow).epsilon(1e-10));
}
