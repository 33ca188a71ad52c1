// Determinism: a fracturing 2P-IKSPH run gives bit-identical states with 1 and 2 threads.
#include <cstdio>
#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "iksph/base/material.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/presets/two_phase_iksph.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/scene/fracture_network.hpp"

namespace {
using method = iksph::presets::two_phase_iksph<2>;
using vec = iksph::vector_t<double, 2>;

struct snapshot {
  std::vector<vec> x, v;
  std::vector<std::uint8_t> state;
  std::size_t events = 0;
};

// A 0.4 m plate, 40 x 40 particles, a well with two hydraulic fractures
// loaded from 16 MPa at 5 kPa/step: the hydraulic fractures start growing at
// about 20.6 MPa (step ~920), so particles fail and water floods within
// the run, so every branch of the stepper (fracture, discrimination, water
// loading, viscosity, stress layer) is exercised.
snapshot run(int threads) {
#if defined(_OPENMP)
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
  const auto mat = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);
  const double dx = 0.01;
  auto blk = iksph::scene::make_block<2>({vec(-0.2, -0.2), vec(0.2, 0.2)}, dx, mat.density);
  iksph::scene::fracture_network<> net;
  net.wells.push_back({vec(0, 0), 0.02});
  net.hydraulic.push_back({vec(0.02, 0), vec(0.06, 0)});
  net.hydraulic.push_back({vec(-0.02, 0), vec(-0.06, 0)});
  iksph::scene::mark_domain(blk.particles, net, 0.6 * dx, 0.25 * dx);
  iksph::tensor_t<double, 2> far;
  far << -10e6, 0, 0, -5e6;
  auto layer = iksph::scene::add_stress_layer(blk, iksph::scene::all_sides, 3, far);
  const method::eos eos({mat.density, mat.bulk_modulus()});
  iksph::scene::set_uniform_stress(blk.particles, eos, far, -0.14 * 15e6);
  iksph::stepper<method>::policies pol{method::kernel(1.3 * dx), eos,
                                       method::stress_model(mat.shear_modulus()),
                                       method::integrator(0.3)};
  pol.boundary = layer;
  pol.fluid_loading.schedule.balance_steps = 0;
  pol.fluid_loading.schedule.initial_pressure = 16e6;
  pol.fluid_loading.schedule.rate = 5e3;
  iksph::stepper<method> s(std::move(blk.particles), pol);
  s.run(1000);
  return {s.particles().x, s.particles().v, s.particles().state, s.events().size()};
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
}  // namespace

TEST_CASE("1 and 2 threads give bit-identical states after 1000 steps of a fracturing run",
          "[validation][determinism]") {
  const snapshot one = run(1);
  const snapshot two = run(2);
#if defined(_OPENMP)
  std::printf("determinism: OpenMP on, compared 1 and %d threads\n", omp_get_max_threads());
  CHECK(omp_get_max_threads() == 2);
#else
  std::printf("determinism: built without OpenMP (1 thread only)\n");
#endif
  std::size_t failed = 0;
  for (const auto st : one.state) failed += st != 0;
  std::printf("determinism: %zu events, %zu failed or water particles after 1000 steps\n",
              one.events, failed);
  CHECK(one.events > 0);  // the run really fractures
  CHECK(one.events == two.events);
  CHECK(bitwise_equal(one.state, two.state));
  CHECK(bitwise_equal(one.x, two.x));
  CHECK(bitwise_equal(one.v, two.v));
}
