// Ready-made configuration: an elastic SPH solid (no fracture, no water).
#pragma once

#include <tuple>

#include "iksph/boundary/concept.hpp"
#include "iksph/correction/concept.hpp"
#include "iksph/eos/linear.hpp"
#include "iksph/fracture/concept.hpp"
#include "iksph/hourglass/concept.hpp"
#include "iksph/integrate/kick_drift_kick.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/kernel/cubic_spline.hpp"
#include "iksph/loading/concept.hpp"
#include "iksph/loading/discrimination.hpp"
#include "iksph/momentum/forms.hpp"
#include "iksph/search/cell_list.hpp"
#include "iksph/stabilisation/concept.hpp"
#include "iksph/stress/jaumann_hypoelastic.hpp"
#include "iksph/viscosity/no_viscosity.hpp"

namespace iksph::presets {

/// The all-off elastic solid: cubic B-spline kernel (the paper's), linear EOS (no energy),
/// Jaumann hypoelasticity, no viscosity, no artificial stress, no gradient
/// correction, no hourglass control, no fracture, no water loading, cell list, kick-drift-kick,
/// free surfaces, the symmetric (conservative) momentum sum. Derive from it and override slots:
///   struct mine : iksph::presets::elastic_solid<2> {
///     using correction = iksph::randles_libersky<2>;
///   };
template <int Dim, class Scalar = double>
struct elastic_solid {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  using kernel = cubic_spline<Dim, Scalar>;
  using eos = linear_eos<Scalar>;
  using stress_model = jaumann_hypoelastic<Dim, Scalar>;
  using viscosity = no_viscosity<Scalar>;
  using artificial_stress = no_artificial_stress<Dim, Scalar>;
  using correction = no_correction<Dim, Scalar>;
  using hourglass = no_hourglass_control<Scalar>;
  using fracture = no_fracture<Scalar>;
  using pair_rule = paper_pair_rule<Scalar>;
  using fluid_loading = no_fluid_loading<Scalar>;
  using neighbour_search = cell_list<Dim, Scalar>;
  using integrator = kick_drift_kick<Scalar>;
  using boundary = no_boundary;
  using momentum = symmetric_momentum;
  using discrimination = flood_discrimination;
  using pair_terms = std::tuple<>;
};

}  // namespace iksph::presets
