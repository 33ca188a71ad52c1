// Extremes: nu = 0.49, loading 10x the paper's largest rate, a well of radius 2 dx. Each runs
// stably (checked by the guard or by the physical bounds of its result) or is refused up front.
#include <cstdio>

#include <catch2/catch.hpp>

#include "iksph/presets/elastic_solid.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

#include "cases/hfnf_case.hpp"
#include "stability/stability_cases.hpp"

TEST_CASE("nu = 0.49: a free vibrating block runs stably under the guard",
          "[stability][extremes]") {
  for (const double nu : {0.14, 0.49}) {
    iksph::stability::block_parameters prm;
    prm.poisson = nu;  // K/G = 2(1 + nu)/(3(1 - 2 nu)) = 49.7 at 0.49: c_p rises, dt falls
    auto s = iksph::stability::make_free_block<iksph::presets::elastic_solid<2>>(prm);
    const auto r = iksph::stability::run_sampled(s, 4000, 50);
    std::printf("nu = %.2f: %zu steps, %.2f s, t = %.3e s: max energy error %.3e %s\n", nu, r.steps,
                r.seconds, s.time(), r.max_dev, r.message.c_str());
    CHECK_FALSE(r.stopped);
    CHECK(r.max_dev < 0.01);
  }
  // nu = 0.5 (incompressible) is refused up front.
  CHECK_THROWS_AS(iksph::elastic_material<>::from_young(17e9, 0.5, 2600), std::invalid_argument);
}

TEST_CASE("HF-NF at 8 kPa/step (10x the paper's largest rate) with a well of radius 2 dx",
          "[stability][extremes][hfnf]") {
  using method = iksph::presets::two_phase_iksph<2>;
  iksph::cases::hfnf_parameters prm;  // METHOD.md case B2: 10/10 MPa, theta = 50 deg
  prm.cells = 50;                     // dx = 2 cm
  prm.well_radius = 2.0 / prm.cells;  // 2 dx
  prm.rate = 8000;                    // C4 is 800 Pa/step
  prm.initial_pressure = 18e6;
  prm.balance_steps = 100;
  const auto r = iksph::cases::run_hfnf<method>(prm);
  const auto& rep = r.report;
  std::printf(
      "HF-NF 50x50, well 2 dx, 8 kPa/step: %zu steps, %zu events, %.1f s; HF %.2f, "
      "approach %.2f, NF %.2f MPa\n",
      r.steps, r.events, r.seconds, rep.hf_initiation ? rep.hf_initiation->pressure / 1e6 : 0.0,
      rep.approaching ? rep.approaching->pressure / 1e6 : 0.0,
      rep.nf_initiation ? rep.nf_initiation->pressure / 1e6 : 0.0);
  // Runs stably: the three characteristic loads appear, in order, within the physical bounds
  // of test_hfnf.cpp (above the confining stress, below sigma_t + the Kirsch hoop stress).
  REQUIRE(rep.hf_initiation);
  REQUIRE(rep.approaching);
  REQUIRE(rep.nf_initiation);
  CHECK(rep.hf_initiation->pressure > prm.sx);
  CHECK(rep.hf_initiation->pressure < 45.5e6);
  CHECK(rep.hf_initiation->pressure <= rep.approaching->pressure);
  CHECK(rep.approaching->pressure <= rep.nf_initiation->pressure);
  CHECK(r.steps < prm.max_steps);
}
