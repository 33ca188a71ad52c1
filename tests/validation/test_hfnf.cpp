// The paper's HF-NF model, coarse: the preset finds the three characteristic loads in order.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "iksph/io/csv.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

#include "cases/hfnf_case.hpp"

TEST_CASE("coarse HF-NF run through the 2P-IKSPH preset finds the characteristic loads in order",
          "[validation][hfnf]") {
  using method = iksph::presets::two_phase_iksph<2>;
  iksph::cases::hfnf_parameters prm;  // case B2 of METHOD.md: 10/10 MPa, theta = 50 deg
  prm.cells = 80;
  // Faster than the paper's 200 Pa/step and started near initiation, so the
  // run takes seconds; still quasi-static: 5 kPa/step is 1.5 MPa per P-wave
  // transit of the plate, against initiation pressures of ~28 MPa.
  prm.rate = 5000;
  prm.initial_pressure = 18e6;
  prm.balance_steps = 100;
  std::vector<iksph::stepper<method>::event_type> log;
  const auto r = iksph::cases::run_hfnf<method>(
      prm, [](iksph::stepper<method>::policies&) {}, &log);
  const auto& rep = r.report;
  auto show = [](const char* n, const auto& o) {
    if (o)
      std::printf("HF-NF 80x80: %-14s %6.2f MPa at step %zu\n", n, o->pressure / 1e6, o->step);
    else
      std::printf("HF-NF 80x80: %-14s none\n", n);
  };
  show("HF initiation", rep.hf_initiation);
  show("approaching", rep.approaching);
  show("NF initiation", rep.nf_initiation);
  std::printf(
      "HF-NF 80x80: modes dilation %d activation %d offset %d crossing %d arrest %d "
      "branching %d; %zu particles, %zu steps, %zu events, %.1f s\n",
      rep.dilation, rep.activation, rep.offset, rep.crossing, rep.arrest, rep.branching,
      r.particles, r.steps, r.events, r.seconds);
  REQUIRE(rep.hf_initiation);
  REQUIRE(rep.approaching);
  REQUIRE(rep.nf_initiation);
  CHECK(rep.hf_initiation->pressure <= rep.approaching->pressure);
  CHECK(rep.approaching->pressure <= rep.nf_initiation->pressure);
  // The HF cannot start below the confining stress (the wall is compressed
  // until p_l exceeds it) nor above sigma_t plus the Kirsch wall hoop stress
  // (tension-only bound 3 S - S + sigma_t = 45.5 MPa at 10/10 MPa).
  CHECK(rep.hf_initiation->pressure > prm.sx);
  CHECK(rep.hf_initiation->pressure < 45.5e6);
  CHECK(rep.dilation);

  // The event log round-trips through the atomic CSV writer.
  iksph::io::csv_table t({"step", "time", "pressure", "particle", "x", "y", "kind"});
  for (const auto& e : log)
    t.add_row({double(e.step), e.time, e.pressure, double(e.particle), e.position[0], e.position[1],
               double(static_cast<int>(e.kind))});
  const auto path = std::filesystem::temp_directory_path() / "iksph_test_hfnf_events.csv";
  t.write(path);
  std::ifstream in(path);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  CHECK(lines == log.size() + 1);
  CHECK(!std::filesystem::exists(path.string() + ".tmp"));
  std::filesystem::remove(path);
}
