// The run's interaction modes and the natural-fracture properties (analysis.hpp).
#include "analysis.hpp"

namespace iksph_app {

std::vector<iksph::scene::natural_fracture_properties<>> nf_properties_of(const scene_spec& sc) {
  std::vector<iksph::scene::natural_fracture_properties<>> out;
  for (const auto& f : sc.fractures) {
    if (f.kind != fracture_kind::natural) continue;
    iksph::scene::natural_fracture_properties<> p;
    p.model = f.model == nf_model_choice::weak_plane
                  ? iksph::scene::natural_fracture_model::weak_plane
                  : iksph::scene::natural_fracture_model::open_slot;
    p.cohesion = f.cohesion;
    p.friction = f.friction;
    p.tensile_strength = f.tensile_strength;
    out.push_back(p);
  }
  return out;
}

iksph::mode_options<double> mode_options_of(const scene_spec& sc) {
  iksph::mode_options<double> o;
  o.min_crack_length = sc.min_crack_length;
  o.balance_steps = sc.balance_steps;
  if (sc.runaway_rate > 0)
    o.runaway_rate = sc.runaway_rate;
  else
    o.runaway_window = 0;  // off
  return o;
}

mode_report_type classify(const mode_context& c, const std::vector<event_type>& events) {
  return iksph::classify_modes(events, c.x0, c.marks, c.network, c.dx, c.options);
}

void classify_final(const mode_context& c, const std::vector<event_type>& events,
                    const point_list& x, run_summary& sum) {
  sum.mode_options = c.options;
  sum.faces = iksph::measure_nf_faces(x, c.x0, c.network, c.dx);
  sum.modes = iksph::classify_modes(events, c.x0, c.marks, c.network, c.dx, c.options, sum.faces);
}

}  // namespace iksph_app
