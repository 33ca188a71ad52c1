// preset_override: the pre-assembled 2P-IKSPH configuration, presets::two_phase_iksph<2>, in a
// few lines, and the same configuration with one slot overridden (the pair rule). Both run a
// small pressurised well with one hydraulic fracture (0.4 m plate, 40 x 40 particles, 10/10 MPa
// confinement, water pressure from 20 MPa at 20 kPa/step) for 1000 steps and print the first
// failure and the event counts (~4 s). The part between "README snippet" marks is the snippet
// of the top-level README.md; this program keeps it compiling.
//
//   preset_override [--help]
//
// Writes nothing. Exit code: 0 when both runs ran (a failure is not required), 1 on an error,
// 2 for a bad command line.
#include <cstdio>
#include <exception>
#include <utility>

#include <iksph/iksph.hpp>

#include "cases/args.hpp"

// ---- README snippet: begin ----
using method = iksph::presets::two_phase_iksph<2>;  // the paper's 2P-IKSPH, pre-assembled

struct opening : iksph::presets::two_phase_iksph<2> {  // the same with one slot overridden:
  using pair_rule = iksph::extrapolated_pair_rule<double, true>;  // moving ghosts + shielding
};

template <class Config>  // method or opening
void run(const char* name) {
  const auto rock = iksph::elastic_material<>::from_young(17e9, 0.14, 2600);  // Pa, -, kg/m^3
  const double dx = 0.01;                                                     // m
  auto blk = iksph::scene::make_block<2>({{-0.2, -0.2}, {0.2, 0.2}}, dx, rock.density);
  iksph::scene::fracture_network<> net;  // a well and one hydraulic fracture: water particles
  net.wells.push_back({{0.0, 0.0}, 0.02});
  net.hydraulic.push_back({{0.02, 0.0}, {0.08, 0.0}});
  iksph::scene::mark_domain(blk.particles, net, 0.6 * dx, 0.25 * dx);
  iksph::tensor_t<double, 2> far;
  far << -10e6, 0, 0, -10e6;  // confinement, Pa, tension positive
  const iksph::mie_grueneisen<> eos({rock.density, rock.bulk_modulus()});
  iksph::scene::set_uniform_stress(blk.particles, eos, far, -0.14 * 20e6);  // start in situ

  typename iksph::stepper<Config>::policies pol{
      iksph::cubic_spline<2>(1.3 * dx), eos, iksph::jaumann_hypoelastic<2>(rock.shear_modulus()),
      iksph::kick_drift_kick<>(0.2, 2e4)};  // CFL 0.2, damping 2e4 1/s (quasi-static)
  pol.boundary = iksph::scene::add_stress_layer(blk, iksph::scene::all_sides, 3, far);
  pol.fracture = iksph::mohr_coulomb<>(25e6, 0.7853981633974483, 25.5e6);  // c, phi, sigma_t
  pol.fluid_loading.schedule.balance_steps = 0;                            // default 3000
  pol.fluid_loading.schedule.initial_pressure = 20e6;                      // Pa
  pol.fluid_loading.schedule.rate = 20e3;                                  // Pa/step
  iksph::stepper<Config> s(std::move(blk.particles), pol);
  s.run(1000);
  // ---- README snippet: end ----

  std::size_t failures = 0, wetted = 0;
  const iksph::fracture_event<double, 2>* first = nullptr;
  for (const auto& e : s.events()) {
    if (e.kind == iksph::event_kind::wetted) {
      ++wetted;
    } else {
      ++failures;
      if (!first) first = &e;
    }
  }
  std::printf("%-8s after %zu steps (p_l = %.2f MPa): %zu failures, %zu wetted", name,
              s.step_count(), s.water_pressure() / 1e6, failures, wetted);
  if (first)
    std::printf("; first failure at %.2f MPa, step %zu, %s\n", first->pressure / 1e6, first->step,
                first->kind == iksph::event_kind::tensile_failure ? "tensile" : "shear");
  else
    std::printf("; no failure\n");
}

constexpr const char* usage =
    "usage: preset_override [--help]\n  runs the 2P-IKSPH preset and an override\n";

int main(int argc, char** argv) try {
  iksph::examples::arguments args("preset_override", usage, argc, argv);
  if (args.next()) return args.is_help() ? args.help() : args.unknown("--help");
  run<method>("method");
  run<opening>("opening");
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "preset_override: error: %s\n", e.what());
  return 1;
}
