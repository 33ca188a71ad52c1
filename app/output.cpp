// The iksph app's output files (VTU/PVD, CSV, JSON) and its progress bar.
#include "output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <toml++/toml.h>
#include <unistd.h>

#include "iksph/base/principal.hpp"
#include "iksph/io/csv.hpp"
#include "iksph/version.hpp"

namespace iksph_app {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(std::numeric_limits<double>::max_digits10) << v;
  return s.str();
}

const char* event_name(iksph::event_kind k) {
  switch (k) {
    case iksph::event_kind::tensile_failure:
      return "tensile";
    case iksph::event_kind::shear_failure:
      return "shear";
    case iksph::event_kind::wetted:
      return "wetted";
  }
  return "unknown";
}

toml::table load_table(const std::optional<iksph::characteristic_load<double>>& l) {
  toml::table t;
  t.insert("reached", l.has_value());
  if (l) {
    t.insert("pressure_Pa", l->pressure);
    t.insert("step", static_cast<std::int64_t>(l->step));
  }
  return t;
}

toml::table stamp_table(const std::optional<iksph::mode_stamp<double>>& m) {
  toml::table t;
  t.insert("reached", m.has_value());
  if (m) {
    t.insert("step", static_cast<std::int64_t>(m->step));
    t.insert("pressure_Pa", m->pressure);
    t.insert("time_s", m->time);
    t.insert("particle", static_cast<std::int64_t>(m->particle));
  }
  return t;
}

const char* root_name(iksph::crack_root r) {
  switch (r) {
    case iksph::crack_root::well:
      return "well";
    case iksph::crack_root::hf_tip:
      return "hf_tip";
    case iksph::crack_root::nf_tip:
      return "nf_tip";
    case iksph::crack_root::nf_intersection:
      return "nf_intersection";
    case iksph::crack_root::nf_along:
      return "nf_along";
    case iksph::crack_root::other:
      break;
  }
  return "other";
}

toml::table crack_table(const iksph::crack<double>& c, double dx) {
  toml::table t{{"root", root_name(c.root)},
                {"root_index", c.root_index},
                {"first", stamp_table(c.first)},
                {"length_dx", c.length / dx},
                {"failures", static_cast<std::int64_t>(c.particles.size())},
                {"far_side", c.far_side}};
  if (c.root == iksph::crack_root::nf_tip) t.insert("tip", c.tip);
  return t;
}

/// summary.json "modes": classify_modes' report (analysis/modes.hpp, docs/modes.md).
toml::table modes_table(const run_summary& r, const scene_spec& s) {
  const auto& m = r.modes;
  const auto& o = r.mode_options;
  const double dx = s.dx();
  std::vector<const fracture_spec*> nfs, hfs;
  for (const auto& f : s.fractures) (f.kind == fracture_kind::natural ? nfs : hfs).push_back(&f);
  toml::table options{{"min_crack_length_dx", o.min_crack_length},
                      {"link_radius_dx", o.link_radius},
                      {"root_radius_dx", o.root_radius},
                      {"touch_radius_dx", o.touch_radius},
                      {"crossing_cone_rad", o.crossing_cone},
                      {"branch_ring_dx", o.branch_ring},
                      {"aperture_threshold_dx", o.aperture_threshold},
                      {"slip_threshold_dx", o.slip_threshold},
                      {"balance_steps", static_cast<std::int64_t>(o.balance_steps)},
                      {"runaway_rate_per_MPa", o.runaway_window > 0 ? o.runaway_rate : 0.0},
                      {"runaway_window", static_cast<std::int64_t>(o.runaway_window)}};
  toml::array cracks;
  for (const auto& c : m.cracks) cracks.push_back(crack_table(c, dx));
  toml::array hydraulic;
  for (std::size_t k = 0; k < m.hydraulic.size(); ++k) {
    const auto& h = m.hydraulic[k];
    toml::table t{{"initiation", stamp_table(h.initiation)},
                  {"arms", static_cast<std::int64_t>(h.arms)},
                  {"branching", h.arms >= 2}};
    if (k < hfs.size()) t.insert("marking", to_string(hfs[k]->marking));
    hydraulic.push_back(std::move(t));
  }
  toml::array natural;
  for (std::size_t k = 0; k < m.natural.size(); ++k) {
    const auto& nf = m.natural[k];
    toml::table t{{"reached", stamp_table(nf.reached)},
                  {"initiation", stamp_table(nf.initiation)},
                  {"crossed", stamp_table(nf.crossed)},
                  {"arrested", nf.arrested}};
    if (k < nfs.size()) {
      t.insert("model", to_string(nfs[k]->model));
      t.insert("marking", to_string(nfs[k]->marking));
      if (nfs[k]->model == nf_model_choice::weak_plane) {
        t.insert("cohesion_Pa", nfs[k]->cohesion);
        t.insert("tensile_strength_Pa", nfs[k]->tensile_strength);
      }
      if (s.contact != contact_choice::none) t.insert("friction", nfs[k]->friction);
    }
    if (nf.dilated) t.insert("dilated", *nf.dilated);
    if (nf.slipped) t.insert("slipped", *nf.slipped);
    if (k < r.faces.size()) {
      const auto& f = r.faces[k];
      t.insert("aperture_m", f.aperture);
      t.insert("slip_m", f.slip);
      t.insert("face_particles", toml::array{static_cast<std::int64_t>(f.n_plus),
                                             static_cast<std::int64_t>(f.n_minus)});
    }
    if (nf.intersection)
      t.insert("intersection_m", toml::array{(*nf.intersection)[0], (*nf.intersection)[1]});
    toml::array tips;
    for (const auto& a : nf.activated_tips) {
      toml::table at = stamp_table(a.at);
      at.erase("reached");
      at.insert("tip", a.tip);
      at.insert("end", a.tip == 0 ? "a" : "b");
      tips.push_back(std::move(at));
    }
    t.insert("activated_tips", std::move(tips));
    toml::array offsets;
    for (const auto ci : nf.offset_cracks)
      if (ci < m.cracks.size()) offsets.push_back(crack_table(m.cracks[ci], dx));
    t.insert("offset_cracks", std::move(offsets));
    t.insert("tip_arms", toml::array{static_cast<std::int64_t>(nf.tip_arms[0]),
                                     static_cast<std::int64_t>(nf.tip_arms[1])});
    t.insert("branches", static_cast<std::int64_t>(nf.branches));
    natural.push_back(std::move(t));
  }
  const auto sm = iksph::summarise_modes(m);
  toml::table flags{{"hf_initiation", load_table(sm.hf_initiation)},
                    {"approaching", load_table(sm.approaching)},
                    {"nf_initiation", load_table(sm.nf_initiation)},
                    {"dilation", sm.dilation},
                    {"activation", sm.activation},
                    {"offset", sm.offset},
                    {"crossing", sm.crossing},
                    {"arrest", sm.arrest},
                    {"branching", sm.branching}};
  toml::table runaway = stamp_table(m.runaway);
  runaway.insert("checked", o.runaway_window > 0);
  return toml::table{{"options", std::move(options)},
                     {"hf_initiation", stamp_table(m.hf_initiation)},
                     {"runaway", std::move(runaway)},
                     {"balance_failures", static_cast<std::int64_t>(m.balance_failures)},
                     {"new_failures", static_cast<std::int64_t>(m.new_failures)},
                     {"cracks", std::move(cracks)},
                     {"hydraulic", std::move(hydraulic)},
                     {"natural", std::move(natural)},
                     {"summary", std::move(flags)}};
}

}  // namespace

double max_principal(double sxx, double sxy, double syy, double szz) {
  Eigen::Matrix2d s;
  s << sxx, sxy, sxy, syy;
  return iksph::principal_stresses<double, 2>(s, szz)[0];
}

run_writer::run_writer(const scene_spec& scene, std::filesystem::path dir)
    : scene_(scene), dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_))
    throw std::runtime_error("cannot create the results folder '" + dir_.string() +
                             "': " + (ec ? ec.message() : "not a directory"));
}

void run_writer::restore_frames(std::vector<std::pair<double, std::string>> frames) {
  pvd_.assign(std::move(frames));
  if (pvd_.size()) pvd_.write(dir_ / files::pvd);  // no series without frames (vtu = false)
}

void run_writer::write_frame(const particle_frame& f) {
  const std::size_t n = f.size();
  std::vector<double> pts(3 * n);
  std::vector<float> vel(3 * n), stress(9 * n), s1(n), pressure(n);
  std::vector<std::uint8_t> damage(n);
  for (std::size_t i = 0; i < n; ++i) {
    pts[3 * i] = f.x[i];
    pts[3 * i + 1] = f.y[i];
    pts[3 * i + 2] = 0;
    vel[3 * i] = float(f.vx[i]);
    vel[3 * i + 1] = float(f.vy[i]);
    vel[3 * i + 2] = 0;
    const float t[9] = {
        float(f.sxx[i]), float(f.sxy[i]), 0, float(f.sxy[i]), float(f.syy[i]), 0, 0, 0,
        float(f.szz[i])};
    std::copy(t, t + 9, stress.begin() + std::ptrdiff_t(9 * i));
    s1[i] = float(max_principal(f.sxx[i], f.sxy[i], f.syy[i], f.szz[i]));
    damage[i] = f.state[i] != 0;
    pressure[i] = float(f.state[i] == 2 ? f.water_pressure : f.p[i]);
  }
  std::vector<vtu::data_array> arrays;
  arrays.push_back(vtu::make_array("velocity", "Float32", 3, vel));
  arrays.push_back(vtu::make_array("stress", "Float32", 9, stress));
  arrays.push_back(vtu::make_array("max_principal_stress", "Float32", 1, s1));
  arrays.push_back(vtu::make_array("damage", "UInt8", 1, damage));
  arrays.push_back(vtu::make_array("state", "UInt8", 1, f.state));
  arrays.push_back(vtu::make_array("pressure", "Float32", 1, pressure));
  char name[64];
  std::snprintf(name, sizeof name, "particles_%09zu.vtu", f.step);
  iksph::io::write_file_atomic(dir_ / name, vtu::unstructured_grid(pts, arrays));
  pvd_.add(f.time, name);
  pvd_.write(dir_ / files::pvd);
}

void run_writer::write_particles_csv(const particle_frame& f) const {
  std::ostringstream s;
  s << std::setprecision(9);
  s << "x_m,y_m,state,max_principal_stress_Pa,pressure_Pa\n";
  for (std::size_t i = 0; i < f.size(); ++i)
    s << f.x[i] << ',' << f.y[i] << ',' << int(f.state[i]) << ','
      << max_principal(f.sxx[i], f.sxy[i], f.syy[i], f.szz[i]) << ','
      << (f.state[i] == 2 ? f.water_pressure : f.p[i]) << '\n';
  iksph::io::write_file_atomic(dir_ / files::particles_csv, s.str());
}

void run_writer::write_history(const std::vector<history_row>& rows) const {
  std::vector<std::string> cols{"step",  "time_s", "water_pressure_Pa",     "damaged",
                                "water", "events", "kinetic_energy_J_per_m"};
  const bool volume = scene_.control == control_choice::volume;
  if (volume)
    for (const char* c : {"injected_volume_m2", "network_volume_m2", "fluid_volume_m2",
                          "fluid_bulk_modulus_Pa", "wet_particles"})
      cols.emplace_back(c);
  iksph::io::csv_table t(cols);
  for (const auto& r : rows) {
    std::vector<double> row{double(r.step),  r.time,           r.water_pressure, double(r.damaged),
                            double(r.water), double(r.events), r.kinetic_energy};
    if (volume) row.insert(row.end(), {r.injected, r.network, r.fluid, r.bulk_modulus, r.wet});
    t.add_row(row);
  }
  t.write(dir_ / files::history);
}

void run_writer::write_events(const std::vector<event_type>& events) const {
  std::ostringstream s;
  s << "step,time_s,water_pressure_Pa,particle,x_m,y_m,kind\n";
  for (const auto& e : events)
    s << e.step << ',' << number(e.time) << ',' << number(e.pressure) << ',' << e.particle << ','
      << number(e.position[0]) << ',' << number(e.position[1]) << ',' << event_name(e.kind) << '\n';
  iksph::io::write_file_atomic(dir_ / files::events, s.str());
}

void run_writer::write_loads(const report_type& r) const {
  std::ostringstream s;
  s << "load,reached,water_pressure_Pa,step\n";
  auto row = [&](const char* name, const auto& l) {
    s << name << ',' << (l ? 1 : 0) << ',' << (l ? number(l->pressure) : "") << ','
      << (l ? std::to_string(l->step) : "") << '\n';
  };
  row("hf_initiation", r.hf_initiation);
  row("approaching", r.approaching);
  row("nf_initiation", r.nf_initiation);
  iksph::io::write_file_atomic(dir_ / files::loads, s.str());
}

void run_writer::write_summary(const run_summary& r) const {
  const scene_spec& s = scene_;
  toml::table scene{{"name", s.name},
                    {"file", s.file.string()},
                    {"description", s.description},
                    {"series", s.series},
                    {"series_variable", s.series_variable},
                    {"series_value", s.series_value},
                    {"resolution", s.resolution},
                    {"file_resolution", s.file_resolution},
                    {"dx_m", s.dx()},
                    {"sigma_x_Pa", s.sigma_x},
                    {"sigma_y_Pa", s.sigma_y},
                    {"rate", s.rate},
                    {"rate_unit", to_string(s.rate_unit)},
                    {"balance_steps", static_cast<std::int64_t>(s.balance_steps)}};
  toml::table config{
      {"kernel", to_string(s.kernel)},
      {"smoothing_h_over_dx", s.smoothing},
      {"criterion", to_string(s.criterion)},
      {"pair_rule", to_string(s.pair_rule)},
      {"contact", to_string(s.contact)},
      {"shield_radius_h", s.shield_radius},
      {"eos", "mie_grueneisen"},
      {"viscosity_alpha", s.viscosity_alpha},
      {"viscosity_beta", s.viscosity_beta},
      {"artificial_stress_epsilon", s.artificial_stress},
      {"artificial_stress_exponent", s.artificial_stress_exponent},
      {"damping_per_s", s.damping},
      {"cfl", s.cfl},
      {"search_radius_dx", s.search_radius},
      {"discrimination_radius_dx", s.discrimination_radius},
      {"initial_stress", s.initial_stress},
      {"initial_field", s.initial_field == initial_field_choice::kirsch ? "kirsch" : "uniform"}};
  toml::table loads{{"hf_initiation", load_table(r.report.hf_initiation)},
                    {"approaching", load_table(r.report.approaching)},
                    {"nf_initiation", load_table(r.report.nf_initiation)}};
  toml::table modes{{"dilation", r.report.dilation}, {"activation", r.report.activation},
                    {"offset", r.report.offset},     {"crossing", r.report.crossing},
                    {"arrest", r.report.arrest},     {"branching", r.report.branching}};
  const double ps = double(r.particles) * double(r.steps);
  toml::table root{{"library_version", IKSPH_VERSION_STRING},
                   {"scene", std::move(scene)},
                   {"configuration", std::move(config)},
                   {"particles", static_cast<std::int64_t>(r.particles)},
                   {"boundary_particles", static_cast<std::int64_t>(r.boundary_particles)},
                   {"steps", static_cast<std::int64_t>(r.steps)},
                   {"events", static_cast<std::int64_t>(r.events)},
                   {"simulated_time_s", r.simulated_time},
                   {"final_water_pressure_Pa", r.final_pressure},
                   {"stop_reason", r.stop_reason},
                   {"run_time_s", r.seconds},
                   {"threads", r.threads},
                   {"cpu_time_s", r.cpu_seconds},
                   {"ns_per_particle_step", ps > 0 ? 1e9 * r.seconds / ps : 0.0},
                   {"characteristic_loads", std::move(loads)},
                   {"interaction_modes", std::move(modes)},
                   {"modes", modes_table(r, s)}};
  if (s.contact != contact_choice::none) {
    root["configuration"].as_table()->insert("residual_friction_angle_deg",
                                             s.residual_friction_angle_deg);
    root["configuration"].as_table()->insert("tip_toughness_Pa_m05", s.tip_toughness);
  }
  if (std::string_view(to_string(s.pair_rule)) == "moving")
    root["configuration"].as_table()->insert("water_force",
                                             s.balanced_water_force ? "balanced" : "legacy");
  if (r.fluid.volume_control) {  // loading.control = "volume" (loading/volume_control.hpp)
    const auto& f = r.fluid;
    root.insert("fluid", toml::table{{"control", "volume"},
                                     {"injection_rate_m2_per_s", s.injection_rate},
                                     {"bulk_modulus_Pa", s.fluid_bulk_modulus},
                                     {"bulk_modulus_used_Pa", f.bulk_modulus},
                                     {"injected_volume_m2", f.injected},
                                     {"initial_fluid_m2", f.initial_fluid},
                                     {"network_volume_m2", f.network},
                                     {"fluid_volume_m2", f.fluid},
                                     {"cavity_volume_m2", f.cavity},
                                     {"crack_opening_m2", f.opening},
                                     {"crack_segments", static_cast<std::int64_t>(f.segments)},
                                     {"dry_volume_m2", f.network - f.fluid}});
    auto& fl = *root["fluid"].as_table();
    fl.insert("flow", f.cubic_law ? "cubic_law" : "instant");
    if (f.cubic_law) {
      fl.insert("viscosity_Pa_s", s.fluid_viscosity);
      fl.insert("min_aperture_m", s.fluid_min_aperture);
      fl.insert("storage_lag_floor", f.storage_lag_floor);
      fl.insert("mass_balance_error", f.mass_balance_error);
      fl.insert("part_filled_nodes", static_cast<std::int64_t>(f.part_filled));
      fl.insert("remapped_volume_m2", f.remapped);
    }
  }
  std::ostringstream out;
  out << toml::json_formatter{root} << '\n';
  iksph::io::write_file_atomic(dir_ / files::summary, out.str());
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long t = std::lround(seconds);
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%lds", t);
  return b;
}

progress::progress(std::string label, std::size_t total_steps, bool quiet, bool eta_is_bound)
    : label_(std::move(label)),
      total_(std::max<std::size_t>(total_steps, 1)),
      quiet_(quiet),
      tty_(isatty(fileno(stderr)) != 0 && !std::getenv("CI") &&
           !(std::getenv("TERM") && std::string(std::getenv("TERM")) == "dumb")),
      eta_word_(eta_is_bound ? "ETA <=" : "ETA"),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void progress::update(std::size_t step, double water_pressure, std::size_t events) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double frac = std::min(1.0, double(step) / double(total_));
  const int decile = static_cast<int>(frac * 10);
  const double since = std::chrono::duration<double>(now - last_).count();
  if (!force_ && (tty_ ? since < 0.2 : (decile == last_decile_ && since < 60))) return;
  last_ = now;
  last_decile_ = decile;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // No estimate from the first second (start-up and the first neighbour lists dominate it).
  const std::string eta =
      frac > 0 && elapsed >= 1 ? format_duration(elapsed * (1 - frac) / frac) : "?";
  char text[256];
  if (tty_) {
    const int width = 28, filled = static_cast<int>(frac * width);
    std::string bar(std::size_t(filled), '#');
    bar.resize(width, '.');
    std::snprintf(text, sizeof text,
                  "\r%s [%s] %3.0f%% step %zu/%zu p_l %.2f MPa, %zu events, %s, %s %s ",
                  label_.c_str(), bar.c_str(), 100 * frac, step, total_, water_pressure / 1e6,
                  events, format_duration(elapsed).c_str(), eta_word_, eta.c_str());
    drawn_ = true;
  } else {
    std::snprintf(text, sizeof text,
                  "%s: %3.0f%% step %zu/%zu p_l %.2f MPa, %zu events, %s elapsed, %s %s\n",
                  label_.c_str(), 100 * frac, step, total_, water_pressure / 1e6, events,
                  format_duration(elapsed).c_str(), eta_word_, eta.c_str());
  }
  std::fputs(text, stderr);
  std::fflush(stderr);
}

void progress::finish(std::size_t step, double water_pressure, std::size_t events) {
  if (quiet_) return;
  force_ = true;
  update(step, water_pressure, events);
  force_ = false;
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace iksph_app
