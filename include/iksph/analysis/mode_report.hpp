// The report of the interaction-mode classifier (analysis/modes.hpp; issue #16 item 3;
// docs/modes.md): its options, the per-fracture and per-tip records, and summarise_modes, which
// derives the booleans of analyse_interaction (characteristic_loads.hpp) from it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "iksph/analysis/characteristic_loads.hpp"
#include "iksph/base/types.hpp"

namespace iksph {

/// Thresholds of classify_modes. Lengths are in units of the particle spacing dx.
template <class Scalar = double>
struct mode_options {
  Scalar min_crack_length = 5;  ///< a crack spans at least this (largest member distance), dx
  Scalar link_radius = 1.5;     ///< failures closer than this (set-up positions) join, dx
  Scalar root_radius = 3;       ///< a crack is rooted at a point when it starts within this, dx
  /// An HF crack reaches an NF when a member comes this close to its line or to a particle
  /// marked with it, dx.
  Scalar touch_radius = 1.5;
  Scalar crossing_cone = Scalar(0.5235987755982988);  ///< half-angle about the HF direction, rad
  Scalar branch_ring = 4;  ///< width of the ring (inner radius root_radius) where arms count, dx
  Scalar aperture_threshold = Scalar(0.01);  ///< dilated: mean aperture above this, dx
  Scalar slip_threshold = Scalar(0.01);      ///< slipped: |mean slip| above this, dx
  /// Failures with step <= this belong to the balance (in-situ equilibration) and start no
  /// crack; 0: only step-0 events.
  std::size_t balance_steps = 0;
  std::size_t first_step = 0;  ///< time window: events before this step are ignored
  std::size_t last_step = std::numeric_limits<std::size_t>::max();  ///< ... and after this one
  Scalar runaway_rate = 200;        ///< runaway: more new failures per MPa of pressure rise
  std::size_t runaway_window = 20;  ///< ... measured over this many consecutive new failures
};

/// When something happened: the event that marks it.
template <class Scalar = double>
struct mode_stamp {
  std::size_t step = 0;
  Scalar time = 0;           ///< s
  Scalar pressure = 0;       ///< water pressure p_l at that step, Pa
  std::size_t particle = 0;  ///< the particle of the event
};

/// Where a crack starts (its first failure), tested in this order.
enum class crack_root : std::uint8_t {
  other = 0,            ///< none of the below (e.g. a domain boundary)
  well = 1,             ///< within root_radius of a well's circle
  hf_tip = 2,           ///< within root_radius of an HF tip (the segment end away from the well)
  nf_tip = 3,           ///< within root_radius of an NF end point
  nf_intersection = 4,  ///< within root_radius of the point where the HF path meets the NF
  nf_along = 5,         ///< within root_radius of an NF line elsewhere (an offset crack)
};

/// A connected set of new failures (tensile or shear events of unmarked particles after the
/// balance, joined by link_radius on the set-up positions) spanning at least min_crack_length.
/// Links never cross an NF segment: the two sides of an NF are separate cracks.
template <class Scalar = double>
struct crack {
  std::vector<std::size_t> particles;  ///< members, in the order they failed
  mode_stamp<Scalar> first;            ///< its first failure (its root)
  Scalar length = 0;                   ///< largest distance between two members, m
  crack_root root = crack_root::other;
  std::int32_t root_index = -1;  ///< index of the well / hydraulic / natural segment it starts at
  int tip = -1;                  ///< nf_tip: 0 = end a of the NF segment, 1 = end b
  bool far_side = false;         ///< starts on the side of root_index's NF away from the well
};

/// One NF tip that started a crack.
template <class Scalar = double>
struct tip_activation {
  int tip;                ///< 0 = end a, 1 = end b of the NF segment
  mode_stamp<Scalar> at;  ///< first failure of the first crack rooted there
};

/// Mean relative displacement of the two faces of an NF (measure_nf_faces), m.
template <class Scalar = double>
struct nf_face_measure {
  Scalar aperture = 0;  ///< mean normal opening (+ face minus - face along the normal), m
  Scalar slip = 0;      ///< mean tangential relative displacement along a -> b, m
  std::size_t n_plus = 0, n_minus = 0;  ///< particles averaged on each face
};

/// Modes of one natural fracture.
template <class Scalar = double>
struct nf_modes {
  /// First wetted event of a particle marked with this NF, or the first member of a crack rooted
  /// at an HF tip or well that comes within touch_radius of the NF, whichever is earlier.
  std::optional<mode_stamp<Scalar>> reached;
  /// First failure of the first crack rooted on this NF (tip, intersection or along it).
  std::optional<mode_stamp<Scalar>> initiation;
  /// First failure of a crack rooted at the intersection on the far side whose farthest member
  /// from the intersection lies at least min_crack_length away within crossing_cone of the HF.
  std::optional<mode_stamp<Scalar>> crossed;
  bool arrested = false;        ///< reached and not crossed
  std::optional<bool> dilated;  ///< mean aperture > aperture_threshold (empty: not measured)
  std::optional<bool> slipped;  ///< |mean slip| > slip_threshold (empty: not measured)
  std::optional<vector_t<Scalar, 2>> intersection;     ///< where the HF's line meets the NF, m
  std::vector<tip_activation<Scalar>> activated_tips;  ///< tips that started cracks, in order
  std::vector<std::size_t> offset_cracks;  ///< indices (mode_report::cracks) of nf_along cracks
  /// Arms at each tip: components of the members of cracks rooted there, inside the ring
  /// [root_radius, root_radius + branch_ring] beyond the tip (half-plane ahead of it), that
  /// cross the ring (a member within link_radius of each rim).
  std::array<std::size_t, 2> tip_arms{0, 0};
  std::size_t branches = 0;  ///< most arms at one tip (2 or more: the NF branches)
};

/// Modes at the tip of one hydraulic segment.
template <class Scalar = double>
struct hf_tip_modes {
  std::optional<mode_stamp<Scalar>> initiation;  ///< first failure of the first crack rooted here
  std::size_t arms = 0;  ///< arms leaving the tip (as nf_modes::tip_arms; 2 or more: branching)
};

/// The report of classify_modes.
template <class Scalar = double>
struct mode_report {
  /// First failure of the first crack rooted at an HF tip or a well.
  std::optional<mode_stamp<Scalar>> hf_initiation;
  /// First new failure at which the last runaway_window new failures came with a pressure rise
  /// (of the running maximum) below runaway_window / runaway_rate MPa.
  std::optional<mode_stamp<Scalar>> runaway;
  std::size_t balance_failures = 0;   ///< failures of unmarked particles with step <= balance
  std::size_t new_failures = 0;       ///< failures of unmarked particles after the balance
  std::vector<crack<Scalar>> cracks;  ///< in order of their first failure
  std::vector<hf_tip_modes<Scalar>> hydraulic;  ///< one per network.hydraulic
  std::vector<nf_modes<Scalar>> natural;        ///< one per network.natural
};

/// The booleans and loads of interaction_report (characteristic_loads.hpp) from a mode report:
/// hf_initiation as is; approaching = the earliest NF reached; nf_initiation = the earliest NF
/// initiation; dilation / activation / offset / crossing / arrest = some NF dilated / has an
/// activated tip / an offset crack / crossed / arrested; branching = two or more arms at one NF
/// tip or one HF tip.
template <class Scalar>
interaction_report<Scalar> summarise_modes(const mode_report<Scalar>& rep) {
  interaction_report<Scalar> out;
  auto load = [](const std::optional<mode_stamp<Scalar>>& s) {
    return s ? std::optional<characteristic_load<Scalar>>(
                   characteristic_load<Scalar>{s->pressure, s->step})
             : std::nullopt;
  };
  auto earliest = [](std::optional<mode_stamp<Scalar>>& acc,
                     const std::optional<mode_stamp<Scalar>>& s) {
    if (s && (!acc || s->step < acc->step)) acc = s;
  };
  out.hf_initiation = load(rep.hf_initiation);
  std::optional<mode_stamp<Scalar>> approach, nf_init;
  for (const auto& nf : rep.natural) {
    earliest(approach, nf.reached);
    earliest(nf_init, nf.initiation);
    out.dilation = out.dilation || nf.dilated.value_or(false);
    out.activation = out.activation || !nf.activated_tips.empty();
    out.offset = out.offset || !nf.offset_cracks.empty();
    out.crossing = out.crossing || nf.crossed.has_value();
    out.arrest = out.arrest || nf.arrested;
    out.branching = out.branching || nf.branches >= 2;
  }
  for (const auto& h : rep.hydraulic) out.branching = out.branching || h.arms >= 2;
  out.approaching = load(approach);
  out.nf_initiation = load(nf_init);
  return out;
}

}  // namespace iksph
