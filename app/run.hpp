// Building a scene's particles and policies, and running it: the template behind run_scene.
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <ctime>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "iksph/analysis/characteristic_loads.hpp"
#include "iksph/base/material.hpp"
#include "iksph/contact/concept.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/io/csv.hpp"
#include "iksph/scene/hfnf_model.hpp"

#include "analysis.hpp"
#include "config.hpp"
#include "output.hpp"
#include "resume.hpp"
#include "scene.hpp"

namespace iksph_app {

namespace detail {

template <class Stepper>
particle_frame make_frame(const Stepper& s) {
  const auto& ps = s.particles();
  particle_frame f;
  f.step = s.step_count();
  f.time = s.time();
  f.water_pressure = s.water_pressure();
  const std::size_t n = ps.n_real;
  for (auto* v : {&f.x, &f.y, &f.vx, &f.vy, &f.sxx, &f.sxy, &f.syy, &f.szz, &f.p}) v->resize(n);
  f.state.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto sig = ps.stress(i);
    f.x[i] = ps.x[i][0];
    f.y[i] = ps.x[i][1];
    f.vx[i] = ps.v[i][0];
    f.vy[i] = ps.v[i][1];
    f.sxx[i] = sig(0, 0);
    f.sxy[i] = sig(0, 1);
    f.syy[i] = sig(1, 1);
    f.szz[i] = ps.stress_zz(i);
    f.p[i] = ps.p[i];
    f.state[i] = ps.state[i];
  }
  return f;
}

template <class Stepper>
history_row make_history(const Stepper& s) {
  const auto& ps = s.particles();
  history_row r;
  r.step = s.step_count();
  r.time = s.time();
  r.water_pressure = s.water_pressure();
  r.kinetic_energy = s.kinetic_energy();
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    r.damaged += ps.state[i] == 1;
    r.water += ps.state[i] == 2;
  }
  r.events = s.events().size();
  if constexpr (requires { s.policy().fluid_loading.volume; }) {  // control = "volume"
    const auto& l = s.policy().fluid_loading;
    if (l.volume_control) {
      r.injected = l.injected_volume();
      r.network = l.network_volume();
      r.fluid = l.fluid_volume();
      r.bulk_modulus = l.bulk_modulus_used();
      r.wet = l.wet_particles(r.water);
    }
  }
  return r;
}

/// The scene's HF-NF model (plate, network, confining stress, initial stress) for
/// iksph::scene::build_hfnf; `support` is the kernel's support radius, m.
inline iksph::scene::hfnf_model<> model_of(const scene_spec& sc, double support) {
  using vec = iksph::vector_t<double, 2>;
  iksph::scene::hfnf_model<> m;
  m.plate = {vec(sc.lower[0], sc.lower[1]), vec(sc.upper[0], sc.upper[1])};
  m.dx = sc.dx();
  m.density = sc.density;
  for (const auto& w : sc.wells) {
    m.network.wells.push_back({vec(w.centre[0], w.centre[1]), w.radius});
    m.well_layouts.push_back(w.layout == well_layout_choice::rings
                                 ? iksph::scene::well_layout::rings
                                 : iksph::scene::well_layout::lattice);
  }
  for (const auto& f : sc.fractures)  // one_row: the band one lattice spacing across the line
    (f.kind == fracture_kind::hydraulic ? m.network.hydraulic : m.network.natural)
        .push_back({vec(f.from[0], f.from[1]), vec(f.to[0], f.to[1]),
                    f.marking == marking_choice::one_row ? m.dx : 0.0});
  m.search_radius_dx = sc.search_radius;
  m.sigma_x = sc.sigma_x;
  m.sigma_y = sc.sigma_y;
  m.ramp_steps = sc.ramp_steps;
  m.support = support;
  m.initial = !sc.initial_stress ? iksph::scene::hfnf_initial_stress::none
              : sc.initial_field == initial_field_choice::kirsch
                  ? iksph::scene::hfnf_initial_stress::kirsch
                  : iksph::scene::hfnf_initial_stress::uniform;
  m.poisson = sc.poisson;
  m.boundary_stress = sc.boundary_stress == boundary_stress_choice::kirsch
                          ? iksph::scene::hfnf_boundary_stress::kirsch
                          : iksph::scene::hfnf_boundary_stress::far_field;
  return m;
}

}  // namespace detail

template <class Config>
run_outcome run_scene(const scene_spec& sc, const run_options& opt) {
  using st = iksph::stepper<Config>;
  const auto mat = iksph::elastic_material<>::from_young(sc.young, sc.poisson, sc.density);
  const double dx = sc.dx(), h = sc.smoothing * dx;
  const typename Config::kernel kernel(h);
  const typename Config::eos eos(
      {sc.density, mat.bulk_modulus(), sc.hugoniot_b, sc.hugoniot_c, sc.gruneisen});
  auto model = iksph::scene::build_hfnf(detail::model_of(sc, kernel.support()), eos);
  const auto& net = model.network;
  const auto& marks = model.marks;
  const auto& x0 = model.x0;
  typename st::policies pol{kernel, eos, typename Config::stress_model(mat.shear_modulus()),
                            typename Config::integrator(sc.cfl, sc.damping)};
  pol.boundary = model.boundary;
  if (sc.layer_at_rest) pol.boundary.velocity = iksph::layer_velocity::at_rest;
  pol.fracture = Config::fracture_entry::make(sc);    // the table's entry (configurations.hpp)
  pol.pair_rule = Config::pair_rule_entry::make(sc);  // the table's entry (configurations.hpp)
  pol.viscosity.alpha = sc.viscosity_alpha;
  pol.viscosity.beta = sc.viscosity_beta;
  pol.viscosity.eta2 = sc.viscosity_eta2;
  pol.artificial_stress = switchable_artificial_stress(
      sc.artificial_stress, sc.artificial_stress_exponent, 1 / sc.smoothing);
  auto& sch = pol.fluid_loading.schedule;
  sch.balance_steps = sc.balance_steps;
  sch.rate = sc.rate;
  sch.rate_unit = sc.rate_unit == rate_unit_choice::pascal_per_step
                      ? iksph::loading_schedule<>::unit::pascal_per_step
                      : iksph::loading_schedule<>::unit::pascal_per_second;
  sch.initial_pressure = sc.initial_pressure;
  sch.max_pressure = sc.max_pressure;
  if constexpr (requires { pol.fluid_loading.volume; }) {  // the pump (loading.control)
    if (sc.control == control_choice::volume) {
      auto& v = pol.fluid_loading.volume;
      pol.fluid_loading.volume_control = true;
      v.balance_steps = sc.balance_steps;
      v.injection_rate = sc.injection_rate;
      v.bulk_modulus = sc.fluid_bulk_modulus;
      v.initial_volume = sc.fluid_initial_volume;
      v.max_pressure = sc.max_pressure;
      if (sc.fluid_flow == flow_choice::cubic_law) {  // [fluid] flow = "cubic_law"
        auto& f = pol.fluid_loading.flow;
        pol.fluid_loading.cubic_law = true;
        f.balance_steps = sc.balance_steps;
        f.injection_rate = sc.injection_rate;
        f.bulk_modulus = sc.fluid_bulk_modulus;
        f.viscosity = sc.fluid_viscosity;
        f.min_aperture = sc.fluid_min_aperture;
        f.storage_lag_floor = sc.fluid_storage_lag_floor;
        f.max_pressure = sc.max_pressure;
      }
    }
  }
  if constexpr (iksph::contact_t<Config>::enabled) {  // [method] contact (configurations.hpp)
    pol.contact = Config::pair_rule_entry::make_contact(sc);
    iksph::scene::assign_contact_planes(pol.contact, model, nf_properties_of(sc));
  }
  typename st::options_type so;
  so.skin_factor = sc.skin;
  so.discrimination_factor = sc.discrimination_radius;

  run_outcome out;
  out.summary.particles = model.particles.n_real;
  out.summary.boundary_particles = model.particles.boundary_count();
  st s(std::move(model.particles), pol, so);
  if (opt.check_only) return out;

  run_writer writer(sc, opt.output);
  out.directory = writer.directory();
  const auto& boundary_kirsch = model.boundary_kirsch;  // confining.boundary_stress = "kirsch"
  // A resumed run continues from its last checkpoint (resume.hpp); without one it starts over.
  std::optional<loop_state> resumed;
  if (opt.resume)
    resumed = read_run_checkpoint(writer.directory(), s);
  else  // a new run in an old folder: no checkpoint of the old run may be resumed later
    remove_run_checkpoints(writer.directory());
  if (!resumed) {  // the scene as read, and how it was run, for the record and for a resume
    std::ifstream in(sc.file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    iksph::io::write_file_atomic(writer.directory() / "scene.toml", text);
    iksph::io::write_file_atomic(
        writer.directory() / resume_files::record,
        "# How this run was started, for `iksph resume` (docs/scene-format.md).\nscene = " +
            toml_string(std::filesystem::absolute(sc.file).string()) +
            "\nresolution = " + std::to_string(sc.resolution) + "\n");
  }
  progress bar(sc.name, sc.max_steps, opt.quiet, sc.stop_at_nf_initiation);
  std::vector<history_row> history{detail::make_history(s)};
  std::size_t last_frame = 0, analysed_events = 0, stop_at = sc.max_steps;
  std::size_t runaway_events = 0;  // the event count at the last runaway check
  std::string reason = "max_steps";
  double seconds_before = 0, cpu_before = 0;  // spent before a resume
  if (resumed) {
    out.resumed_from = s.step_count();
    history = std::move(resumed->history);
    writer.restore_frames(std::move(resumed->frames));
    last_frame = resumed->last_frame, analysed_events = resumed->analysed_events;
    stop_at = resumed->stop_at, runaway_events = resumed->runaway_events;
    reason = resumed->reason;
    seconds_before = resumed->seconds, cpu_before = resumed->cpu_seconds;
    if (boundary_kirsch.active()) boundary_kirsch.apply(s.policy().boundary, s.water_pressure());
  } else if (sc.vtu) {
    writer.write_frame(detail::make_frame(s));
  }
  const mode_context modes{x0, marks, net, dx, mode_options_of(sc)};  // analysis.hpp
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  auto last_checkpoint = t0;
  auto spent = [&] {
    return std::pair{
        seconds_before +
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
        cpu_before + double(std::clock() - c0) / CLOCKS_PER_SEC};
  };
  while (s.step_count() < stop_at) {
    s.step();
    if (boundary_kirsch.active()) boundary_kirsch.apply(s.policy().boundary, s.water_pressure());
    const std::size_t n = s.step_count();
    if (n % sc.history_every == 0) {
      history.push_back(detail::make_history(s));
      if (!std::isfinite(history.back().kinetic_energy)) {
        reason = "diverged";
        out.diverged = true;
        break;
      }
    }
    if (sc.vtu && sc.vtu_every && n % sc.vtu_every == 0) {
      writer.write_frame(detail::make_frame(s));
      last_frame = n;
      // Long runs: the history and the event log so far, next to each frame.
      writer.write_history(history);
      writer.write_events(s.events());
    }
    if (sc.stop_at_nf_initiation && stop_at == sc.max_steps && n % 50 == 0 &&
        s.events().size() != analysed_events) {
      analysed_events = s.events().size();
      if (const auto nf =
              iksph::analyse_interaction(s.events(), marks, net, x0, dx).nf_initiation) {
        stop_at = std::min(sc.max_steps, std::max(n, nf->step + sc.steps_after_nf_initiation));
        reason = "nf_initiation";
      }
    }
    // [analysis] runaway_rate > 0: stop when the damage runs away from the pressure, checked at
    // the history cadence (classify_modes reads the whole log).
    if (sc.runaway_rate > 0 && n % sc.history_every == 0 && s.events().size() != runaway_events) {
      runaway_events = s.events().size();
      if (classify(modes, s.events()).runaway) {
        reason = "runaway";
        break;
      }
    }
    bar.update(n, s.water_pressure(), s.events().size());
    if (sc.checkpoint_every > 0 && s.step_count() < stop_at &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count() >=
            sc.checkpoint_every) {
      const auto [sec, cpu] = spent();
      write_run_checkpoint(writer.directory(), s,
                           loop_state{history, writer.frames(), last_frame, analysed_events,
                                      stop_at, runaway_events, reason, sec, cpu});
      last_checkpoint = std::chrono::steady_clock::now();
    }
  }
  bar.finish(s.step_count(), s.water_pressure(), s.events().size());
  auto& sum = out.summary;
  std::tie(sum.seconds, sum.cpu_seconds) = spent();
  sum.steps = s.step_count();
  sum.events = s.events().size();
  sum.simulated_time = s.time();
  sum.final_pressure = s.water_pressure();
  sum.stop_reason = reason;
  if constexpr (requires { s.policy().fluid_loading.volume; }) {
    const auto& l = s.policy().fluid_loading;
    if (l.volume_control) {
      auto& f = sum.fluid;
      f.volume_control = true;
      f.injected = l.injected_volume(), f.network = l.network_volume();
      f.fluid = l.fluid_volume();
      f.initial_fluid = l.cubic_law ? l.flow.initial_content() : l.volume.initial_fluid();
      f.bulk_modulus = l.bulk_modulus_used();
      f.cavity = l.network().cavity, f.opening = l.network().opening;
      f.segments = l.network().segments;
      f.cubic_law = l.cubic_law;
      f.mass_balance_error = l.cubic_law ? l.flow.mass_balance_error() : 0.0;
      f.part_filled = l.cubic_law ? l.flow.part_filled_nodes() : 0;
      f.remapped = l.cubic_law ? l.flow.remapped_volume() : 0.0;
      f.storage_lag_floor = l.cubic_law && l.flow.storage_lag_floor;  // as the run used it
    }
  }
#if defined(_OPENMP)
  sum.threads = omp_get_max_threads();
#endif
  sum.report = iksph::analyse_interaction(s.events(), marks, net, x0, dx);
  classify_final(modes, s.events(), s.particles().x, sum);  // summary.json "modes"
  if (history.back().step != sum.steps) history.push_back(detail::make_history(s));
  const particle_frame last = detail::make_frame(s);
  if (sc.vtu && last_frame != sum.steps) writer.write_frame(last);
  if (sc.particles_csv) writer.write_particles_csv(last);
  writer.write_history(history);
  writer.write_events(s.events());
  writer.write_loads(sum.report);
  writer.write_summary(sum);
  remove_run_checkpoints(writer.directory());
  return out;
}

}  // namespace iksph_app
