// The 2P-IKSPH method of the paper, pre-assembled: one line for a downstream code.
#pragma once

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/correction/concept.hpp"
#include "iksph/eos/mie_grueneisen.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"
#include "iksph/hourglass/concept.hpp"
#include "iksph/integrate/kick_drift_kick.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/kernel/cubic_spline.hpp"
#include "iksph/loading/discrimination.hpp"
#include "iksph/loading/two_phase_loading.hpp"
#include "iksph/momentum/forms.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/search/cell_list.hpp"
#include "iksph/stabilisation/concept.hpp"
#include "iksph/stress/jaumann_hypoelastic.hpp"
#include "iksph/viscosity/monaghan.hpp"

namespace iksph::presets {

/// 2P-IKSPH (two phases, improved kernel SPH; the paper in shared/seed):
/// cubic B-spline kernel, Mie-Grueneisen EOS (Eq. 3), Jaumann hypoelasticity
/// (Eq. 4-5), Monaghan viscosity (T_ij), Mohr-Coulomb with tension cut-off
/// (Eq. 10-11), the paper's pair rule dD_ij = xi_i dW_ij (Eq. 12), 2P-IKSPH
/// water loading (Eq. 6-9) with the paper's schedule, cell linked list,
/// kick-drift-kick, confining stress through a boundary layer.
///   using method = iksph::presets::two_phase_iksph<2>;
///   iksph::stepper<method> s(particles, policies);
/// It is elastic_solid with the slots it changes: the EOS, viscosity, fracture criterion, water
/// loading and discrimination, and the confining layer (the kernel, stress model, search,
/// integrator, pair rule and momentum form are elastic_solid's).
/// Override a slot:
///   struct opening : iksph::presets::two_phase_iksph<2> {
///     using pair_rule = iksph::shielded_pair_rule<>;
///   };
template <int Dim, class Scalar = double>
struct two_phase_iksph : elastic_solid<Dim, Scalar> {
  using eos = mie_grueneisen<Scalar>;
  using viscosity = monaghan_viscosity<Scalar>;
  using fracture = mohr_coulomb<Scalar>;
  using fluid_loading = two_phase_loading<Scalar>;
  using discrimination = flood_discrimination;
  using boundary = stress_layer<Dim, Scalar>;
};

}  // namespace iksph::presets
