// Characteristic loads and interaction modes of a hydraulic-natural fracture run, read off the
// event log.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "iksph/base/state.hpp"
#include "iksph/scene/fracture_network.hpp"

namespace iksph {

/// One characteristic load: the water pressure and the step at which it happened.
template <class Scalar = double>
struct characteristic_load {
  Scalar pressure;  ///< p_l, Pa
  std::size_t step;
};

/// The three characteristic loads of ../shared/METHOD.md Sect. "Characteristic
/// loads" and the interaction modes (paper Fig. 14). Absent loads stay empty.
template <class Scalar = double>
struct interaction_report {
  std::optional<characteristic_load<Scalar>>
      hf_initiation;  ///< first new failure near an HF tip or the well
  std::optional<characteristic_load<Scalar>> approaching;  ///< first NF particle reached by water
  std::optional<characteristic_load<Scalar>>
      nf_initiation;        ///< first new failure near an NF (tip or along it)
  bool dilation = false;    ///< water entered an NF (it is pressurised)
  bool activation = false;  ///< new cracks started at an NF tip
  bool offset = false;      ///< new cracks started along an NF away from its tips
  bool crossing = false;    ///< new cracks beyond an NF, on the side away from the well
  bool arrest = false;      ///< water reached an NF and no crossing happened
  bool branching = false;   ///< two or more distinct new cracks leave one NF tip
};

namespace detail {
template <class Scalar>
Scalar distance_to_segment(const vector_t<Scalar, 2>& p, const scene::segment<Scalar>& s,
                           Scalar* along = nullptr) {
  const vector_t<Scalar, 2> d = s.b - s.a;
  const Scalar t = std::clamp((p - s.a).dot(d) / d.squaredNorm(), Scalar(0), Scalar(1));
  if (along) *along = t;
  return (p - (s.a + t * d)).norm();
}
}  // namespace detail

/// Reads the loads and modes off `events` (stepper::events()), the set-up
/// `marks` (scene::mark_domain), the `network` and the set-up positions
/// `x0`, with particle spacing `dx`. Rules, each with "near" meaning within
/// `near_factor` dx (default 3):
/// - HF initiation: first failure of an unmarked particle near an HF tip
///   (the end of a hydraulic segment away from the well) or near the well.
/// - approaching: first `wetted` event of a particle marked natural.
/// - NF initiation: first failure of an unmarked particle near an NF at or
///   after the approaching step (earlier failures near an NF belong to the
///   approaching HF's tip, not to the NF); at a tip (within near of an end
///   point) -> activation, else -> offset.
/// - dilation: an NF particle was wetted. crossing: an unmarked particle
///   failed more than `near` beyond the NF line (on the side away from the
///   well), within the NF's span. arrest: approached and not crossing.
/// - branching: the new failures in the annulus [near, 2.5 near] around an NF
///   tip form two or more angular clusters separated by more than 45 deg.
template <class Scalar, class Events>
interaction_report<Scalar> analyse_interaction(const Events& events,
                                               const scene::domain_marks& marks,
                                               const scene::fracture_network<Scalar>& network,
                                               const std::vector<vector_t<Scalar, 2>>& x0,
                                               Scalar dx, Scalar near_factor = 3) {
  interaction_report<Scalar> rep;
  const Scalar near = near_factor * dx;
  auto near_hf_tip_or_well = [&](const vector_t<Scalar, 2>& p) {
    for (const auto& w : network.wells)
      if ((p - w.centre).norm() < w.radius + near) return true;
    for (const auto& s : network.hydraulic) {
      Scalar da = std::numeric_limits<Scalar>::max();
      for (const auto& w : network.wells) da = std::min(da, (s.a - w.centre).norm());
      Scalar db = std::numeric_limits<Scalar>::max();
      for (const auto& w : network.wells) db = std::min(db, (s.b - w.centre).norm());
      const auto& tip = da > db ? s.a : s.b;
      if ((p - tip).norm() < near) return true;
    }
    return false;
  };
  std::vector<std::vector<Scalar>> tip_angles(2 * network.natural.size());
  for (const auto& e : events) {
    const std::size_t i = e.particle;
    const bool failure = e.kind != event_kind::wetted;
    const auto& p = x0[i];
    const characteristic_load<Scalar> load{e.pressure, e.step};
    if (!failure) {
      if (marks.kind[i] == scene::mark_kind::natural) {
        rep.dilation = true;
        if (!rep.approaching) rep.approaching = load;
      }
      continue;
    }
    if (marks.kind[i] != scene::mark_kind::none) continue;
    if (!rep.hf_initiation && near_hf_tip_or_well(p)) rep.hf_initiation = load;
    for (std::size_t k = 0; k < network.natural.size(); ++k) {
      const auto& s = network.natural[k];
      Scalar t = 0;
      const Scalar d = detail::distance_to_segment(p, s, &t);
      const Scalar da = (p - s.a).norm(), db = (p - s.b).norm();
      if (d < near && rep.approaching) {
        const bool at_tip = std::min(da, db) < near;
        if (!rep.nf_initiation) {
          rep.nf_initiation = load;
          (at_tip ? rep.activation : rep.offset) = true;
        } else if (at_tip) {
          rep.activation = true;
        }
      }
      for (int end = 0; end < 2; ++end) {
        const auto& tip = end ? s.b : s.a;
        const Scalar r = (p - tip).norm();
        if (r >= near && r <= Scalar(2.5) * near)
          tip_angles[2 * k + end].push_back(std::atan2(p[1] - tip[1], p[0] - tip[0]));
      }
      // Beyond the NF line, away from the nearest well, inside the NF's span.
      if (!network.wells.empty() && t > 0 && t < 1 && d > near && d < 4 * near) {
        const vector_t<Scalar, 2> nrm(-(s.b - s.a)[1], (s.b - s.a)[0]);
        const Scalar side_p = (p - s.a).dot(nrm), side_w = (network.wells[0].centre - s.a).dot(nrm);
        if (side_p * side_w < 0) rep.crossing = true;
      }
    }
  }
  rep.arrest = rep.approaching.has_value() && !rep.crossing;
  for (auto& a : tip_angles) {
    if (a.size() < 2) continue;
    std::sort(a.begin(), a.end());
    int clusters = 0;
    const Scalar gap = Scalar(0.7853981633974483);
    for (std::size_t q = 0; q < a.size(); ++q) {
      const Scalar next = q + 1 < a.size() ? a[q + 1] : a[0] + Scalar(6.283185307179586);
      if (next - a[q] > gap) ++clusters;
    }
    if (clusters >= 2) rep.branching = true;
  }
  return rep;
}

}  // namespace iksph
