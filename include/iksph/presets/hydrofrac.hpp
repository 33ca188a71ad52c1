// The recommended configuration for HF-NF studies: 2P-IKSPH with contact and friction for failed
// particles (and, through the scene, natural fractures as weak planes).
#pragma once

#include "iksph/contact/coulomb.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/presets/two_phase_iksph.hpp"

namespace iksph::presets {

/// `two_phase_iksph` with the slots that answer whether a hydraulic fracture crosses a natural
/// fracture, is arrested by it, or opens it (docs/contact.md):
/// - contact = coulomb_contact: a failed particle is open or closed. Closed, it keeps its mass,
///   moves and carries no tension and at most Coulomb friction on its crack plane (residual
///   friction angle, default 30 deg), on the effective stress sigma + p_f I: a closed slit
///   carries its normal stress (the paper's open slot releases it and breaks the well of A1 and
///   A2 in the balance). It opens when its effective normal stress turns tensile (a
///   pressurised slit at p = sigma_n) and closes when its faces come back.
/// - pair_rule = extrapolated_pair_rule<Scalar, true> (moving ghosts with shielding): an open
///   crack, one particle wide or more, opens as Sneddon's (docs/validation.md); run it at
///   CFL 0.2, as every moving-ghost case.
/// Natural fractures as weak planes (cohesion, friction, tensile strength) are the scene's
/// choice: scene::assign_contact_planes with natural_fracture_model::weak_plane.
/// Still the paper's: kernel, EOS, stress model, viscosity, rock criterion, water loading
/// (uniform p_l: the fluid model of issue #17 is to come), flood discrimination, confining layer.
///   using method = iksph::presets::hydrofrac<2>;
template <int Dim, class Scalar = double>
struct hydrofrac : two_phase_iksph<Dim, Scalar> {
  using contact = coulomb_contact<Dim, Scalar>;
  using pair_rule = extrapolated_pair_rule<Scalar, true>;
};

}  // namespace iksph::presets
