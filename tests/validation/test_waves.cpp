// Elastic wave speeds: a P pulse travels at c_p in plane strain and in 3D.
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/correction/randles_libersky.hpp"
#include "iksph/kernel/kernels.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/wave_case.hpp"

namespace {
template <class K, bool Corrected>
struct cfg : iksph::presets::elastic_solid<K::dimension> {
  using kernel = K;
  using correction = std::conditional_t<Corrected, iksph::randles_libersky<K::dimension>,
                                        iksph::no_correction<K::dimension>>;
};

template <class C>
double measure(const char* name, iksph::cases::wave_parameters prm) {
  const auto r = iksph::cases::run_wave<C>(prm);
  std::printf(
      "P wave %-22s h/dx %.2f: c = %8.2f m/s, c_p = %8.2f m/s, error %.4f (%zu particles, %.2f "
      "s)\n",
      name, prm.h_over_dx, r.speed, r.exact, r.relative_error, r.particles, r.seconds);
  return r.relative_error;
}
}  // namespace

// Tolerance 3% (issue #2). The uncorrected SPH gradient of a linear field on a
// lattice is off by |M - I| (about 1e-2 for the cubic spline at h = 1.3 dx,
// 2.6e-2 for Wendland C2: see test_kernels), which scales the stiffness; the
// cubic spline (the paper's kernel) therefore passes at 1.3 dx, Wendland C2
// needs h = 1.5 dx. All measured values are printed.
TEST_CASE("P-wave speed in plane strain within 3% of c_p", "[validation][waves]") {
  using namespace iksph;
  cases::wave_parameters prm;
  CHECK(measure<cfg<cubic_spline<2>, false>>("cubic spline", prm) < 0.03);
  CHECK(measure<cfg<cubic_spline<2>, true>>("cubic spline+correction", prm) < 0.03);
  prm.h_over_dx = 1.5;
  CHECK(measure<cfg<wendland_c2<2>, false>>("Wendland C2", prm) < 0.03);
  CHECK(measure<cfg<quintic_spline<2>, false>>("quintic spline", prm) < 0.03);
}

TEST_CASE("P-wave speed in 3D within 3% of c_p", "[validation][waves][3d]") {
  using namespace iksph;
  cases::wave_parameters prm;
  prm.pulse_width = 4;
  prm.travel = 20;
  prm.length = 76;
  prm.width = 24;
  prm.band = 3;
  CHECK(measure<cfg<cubic_spline<3>, false>>("3D cubic spline", prm) < 0.03);
}
