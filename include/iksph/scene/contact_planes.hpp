// The planes a contact model needs for the set-up fractures of an HF-NF scene: the crack plane of
// each hydraulic fracture and natural fracture particle, the cavity of a well's water, and the
// natural fracture as a weak plane of intact rock.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"
#include "iksph/scene/fracture_network.hpp"
#include "iksph/scene/hfnf_model.hpp"

namespace iksph::scene {

/// How a natural fracture enters the model.
enum class natural_fracture_model {
  /// The paper's: its particles fail at set-up. Without contact they are stress-free frozen
  /// ghosts (an open slot); with contact a cohesionless crack of friction `friction`.
  open_slot,
  /// Intact rock carrying a weak plane along the fracture (cohesion, friction, tensile strength):
  /// it keeps the in-situ stress and fails (opens or slips) by its own criterion.
  weak_plane,
};

/// The properties of a natural fracture. Defaults: the paper's open slot; mu = 0.6 (Byerlee).
template <class Scalar = double>
struct natural_fracture_properties {
  natural_fracture_model model = natural_fracture_model::open_slot;
  Scalar cohesion = 0;          ///< c_NF, Pa (weak plane)
  Scalar friction = 0.6;        ///< mu_NF, coefficient
  Scalar tensile_strength = 0;  ///< T_NF, Pa (weak plane)

  void validate() const {
    auto bad = [](Scalar x) { return !(x >= 0) || !std::isfinite(x); };
    if (bad(cohesion))
      throw std::invalid_argument("natural fracture: 'cohesion' must be finite and >= 0 Pa");
    if (bad(friction))
      throw std::invalid_argument("natural fracture: 'friction' must be finite and >= 0");
    if (bad(tensile_strength))
      throw std::invalid_argument(
          "natural fracture: 'tensile_strength' must be finite and >= 0 Pa");
  }
};

/// Gives `contact` (e.g. coulomb_contact<2>, contact/coulomb.hpp) the planes of the set-up
/// fractures of `sc`: a well's water particles are cavities, a hydraulic fracture's a crack
/// along it (residual friction), a natural fracture's by `nf` (one entry for every NF, or one
/// per NF in network order): an open slot is a crack along it of friction mu_NF; a weak plane
/// turns its particles back to intact (they keep the stress set up) with the NF's plane.
template <class Contact, class Scalar>
void assign_contact_planes(Contact& contact, hfnf_scene<Scalar>& sc,
                           const std::vector<natural_fracture_properties<Scalar>>& nf) {
  const std::size_t n_nf = sc.network.natural.size();
  if (!(nf.size() == 1 || nf.size() == n_nf))
    throw std::invalid_argument(
        "assign_contact_planes: give one natural-fracture entry or one per "
        "natural fracture (" +
        std::to_string(n_nf) + "), not " + std::to_string(nf.size()));
  for (const auto& p : nf) p.validate();
  auto& ps = sc.particles;
  const std::size_t nr = ps.n_real;
  for (std::size_t i = 0; i < nr; ++i) {
    const auto k = sc.marks.kind[i];
    const std::size_t idx = static_cast<std::size_t>(sc.marks.index[i]);
    if (k == mark_kind::well) {
      contact.set_cavity(nr, i);
    } else if (k == mark_kind::hydraulic) {
      contact.set_crack_plane(nr, i, segment_normal(sc.network.hydraulic[idx]));
    } else if (k == mark_kind::natural) {
      const auto& p = nf.size() == 1 ? nf[0] : nf[idx];
      const auto n = segment_normal(sc.network.natural[idx]);
      if (p.model == natural_fracture_model::weak_plane) {
        ps.state[i] = static_cast<std::uint8_t>(particle_state::intact);
        contact.set_weak_plane(nr, i, n, p.cohesion, p.friction, p.tensile_strength);
      } else {
        contact.set_crack_plane(nr, i, n, p.friction);
      }
    }
  }
}

}  // namespace iksph::scene
