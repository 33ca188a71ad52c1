// The run's reading of its interaction modes (classify_modes, analysis/modes.hpp; the scene's
// [analysis]) and the contact model's natural-fracture properties: plain functions, compiled
// once (analysis.cpp) rather than in each configuration's translation unit.
#pragma once

#include <vector>

#include "iksph/analysis/modes.hpp"
#include "iksph/base/types.hpp"
#include "iksph/scene/contact_planes.hpp"
#include "iksph/scene/fracture_network.hpp"

#include "output.hpp"
#include "scene.hpp"

namespace iksph_app {

using point_list = std::vector<iksph::vector_t<double, 2>>;

/// The properties of the scene's natural fractures, one per natural fracture in network order
/// (the order of run.hpp's model_of), for scene::assign_contact_planes.
std::vector<iksph::scene::natural_fracture_properties<>> nf_properties_of(const scene_spec& sc);

/// The thresholds of classify_modes from the scene's [analysis]: min_crack_length (dx), the
/// balance (loading.balance_steps, as rescaled), runaway_rate (0: off, runaway_window = 0); the
/// others the library's defaults.
iksph::mode_options<double> mode_options_of(const scene_spec& sc);

/// The inputs of classify_modes that a run fixes at set-up.
struct mode_context {
  const point_list& x0;  ///< set-up positions of the real particles, m
  const iksph::scene::domain_marks& marks;
  const iksph::scene::fracture_network<double>& network;
  double dx;  ///< m
  iksph::mode_options<double> options;
};

/// classify_modes on the event log, without face measures (dilated and slipped left empty).
mode_report_type classify(const mode_context& c, const std::vector<event_type>& events);

/// The end of a run: the faces of each natural fracture at the positions `x` (measure_nf_faces)
/// into `sum.faces`, classify_modes with them into `sum.modes`, and the options into
/// `sum.mode_options`.
void classify_final(const mode_context& c, const std::vector<event_type>& events,
                    const point_list& x, run_summary& sum);

}  // namespace iksph_app
