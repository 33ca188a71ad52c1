// Volume-controlled injection with a fluid mass balance (issue #17 item 1): a pump injects a
// volume rate Q into the fracture network; the network pressure follows from the fluid's
// compressibility and the network's volume, which the stepper measures from the kinematics
// (core/network_volume.hpp) and hands to the model after every drift.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "iksph/loading/concept.hpp"

namespace iksph {

/// The fluid network as a graph, for a flow model (loading/cubic_law_loading.hpp; the stepper fills
/// it only for a model with `wants_topology`). A node is a crack segment (the distinct face-partner
/// pair of one or two open water particles, its aperture their separation's growth since set-up),
/// a water particle without partners or closed (aperture 0), or the well (all cavity particles).
/// Nodes whose particles are within 1.5 spacings are linked, at the particles' nearest distance.
template <std::floating_point Scalar = double>
struct fluid_topology {
  struct link {
    std::uint32_t a, b;  ///< nodes, a < b
    Scalar distance;     ///< m
  };
  std::vector<index_type> particle;    ///< the water particles, ascending
  std::vector<std::uint32_t> node_of;  ///< the node of each of `particle`
  std::vector<Scalar> aperture;        ///< per node, m (the well: its diameter)
  std::vector<Scalar> storage_length;  ///< per node: volume / aperture, m (3D: m^2)
  std::vector<std::uint32_t> faces;    ///< per node: the solid particles it pushes on
  std::vector<link> links;
  std::int64_t cavity = -1;  ///< the well's node (-1: none)
  [[nodiscard]] std::size_t nodes() const noexcept { return aperture.size(); }
};

/// The fluid network's volume as the stepper measured it (m^2 per unit thickness in 2D, m^3 in
/// 3D): the cavities (a well's water, its current size from the wall) and the opening of the
/// water-filled cracks (the displacement jump of their face partners since they opened).
template <std::floating_point Scalar = double>
struct fluid_network {
  Scalar cavity = 0;         ///< the cavities' volume
  Scalar opening = 0;        ///< the cracks' opening volume
  std::size_t segments = 0;  ///< crack segments counted (distinct face-partner pairs)
  /// The solid particles the fluid pushes on (two per segment, the cavity's wall) and their
  /// inertia per face length, rho dx (2D) or rho dx (3D: per face area, rho dx): what bounds the
  /// fluid stiffness an explicit step can carry.
  std::size_t faces = 0;
  Scalar face_area = 0;             ///< their face length (2D, m) or area (3D, m^2)
  Scalar face_inertia = 0;          ///< rho dx, kg/m^2
  fluid_topology<Scalar> topology;  ///< for a flow model only (empty otherwise)
  [[nodiscard]] Scalar total() const noexcept { return cavity + opening; }
};

/// A fluid-loading model that wants the measured network (loading/volume_control.hpp): it has
/// `update(n, t, network)`, which the stepper calls instead of `update(n, t)`.
template <class L>
concept NetworkFluidLoading = FluidLoading<L> &&
    requires(L l, std::size_t n, typename L::scalar_type t,
             const fluid_network<typename L::scalar_type>& net) {
  l.update(n, t, net);
};

/// Whether the stepper should measure the network for `l` now: `l.measures_network()` when the
/// model has it (a model that switches between control modes at run time), else true.
template <NetworkFluidLoading L>
[[nodiscard]] bool measures_network(const L& l) {
  if constexpr (requires {
                  { l.measures_network() } -> std::convertible_to<bool>;
                })
    return l.measures_network();
  else
    return true;
}

/// Whether a network model may want the network as a graph (`L::wants_topology`, a flow model).
template <class L>
[[nodiscard]] constexpr bool wants_topology() {
  if constexpr (requires { L::wants_topology; })
    return L::wants_topology;
  else
    return false;
}

/// Whether it wants it now: `l.measures_topology()` when the model has it (one that switches
/// between instant flow and a flow model at run time), else wants_topology<L>().
template <class L>
[[nodiscard]] bool measures_topology(const L& l) {
  if constexpr (!wants_topology<L>())
    return false;
  else if constexpr (requires {
                       { l.measures_topology() } -> std::convertible_to<bool>;
                     })
    return l.measures_topology();
  else
    return true;
}

/// Volume control with instant flow: one pressure in the whole network. During the in-situ
/// balance (`balance_steps`) the network is drained (p = 0) and the fluid follows its volume;
/// from then on the pump adds Q dt per step. The fluid's "mass" M (its volume at p = 0) and the
/// network's volume V (initial_volume + the measured cavities + the crack opening) give the
/// pressure through the fluid's compressibility, d(ln rho_f) = dp / K:
///     dp = K (d ln M - d ln V)   while the network is full (p > 0),
///     p = K ln(M / V)            when it fills again (M >= V after a dry spell, p = 0),
/// clamped to [0, max_pressure]; below 0 the fluid does not fill the network (a lag: the
/// crack is dry at p = 0). A newly failed particle that joins the water set adds no volume
/// until its faces open, so the pressure falls as a crack grows: growth is stable under volume
/// control.
///
/// **The fluid stiffness an explicit step can carry.** The fluid couples every face: N face
/// particles of inertia rho dx per face length see the spring K N ds / V, which an explicit step
/// dt carries only if K < 4 rho dx V / (N ds dt^2) (ds the face length per particle). Water
/// (2.2 GPa) in a small network exceeds that by orders of magnitude, so each step uses
///     K = min(K_f, stiffness_safety * rho dx V / (N ds dt^2))
/// (the weakly compressible fluid of SPH and DEM hydraulic-fracture codes). The end state of a
/// slow injection does not depend on K once V / K is small against the network's compliance
/// dV/dp; `effective_bulk_modulus()` reports the K of the last step so that a user can check it.
template <std::floating_point Scalar = double>
struct volume_controlled_loading {
  using scalar_type = Scalar;
  static constexpr bool enabled = true;

  std::size_t balance_steps = 3000;  ///< in-situ stress balance at p = 0, steps
  /// Q, m^2/s per unit thickness (2D), m^3/s (3D), >= 0; may be changed between steps (the
  /// injected volume accumulates Q dt).
  Scalar injection_rate = 0;
  Scalar bulk_modulus = 2.2e9;  ///< K_f, Pa (water), > 0
  /// The network's volume that the stepper does not measure (a notch's physical volume), m^2;
  /// with no cavity and no opening at the start it must be > 0 (else p = K_f ln(M / 0)).
  Scalar initial_volume = 0;
  Scalar max_pressure = 1e12;      ///< Pa, a cap (e.g. the pump's)
  Scalar stiffness_safety = 0.25;  ///< of the explicit bound above, in (0, 4)

  void validate() const {
    auto bad = [](const char* field, const std::string& allowed) {
      throw std::invalid_argument(std::string("volume_controlled_loading: '") + field +
                                  "' must be " + allowed);
    };
    if (!(injection_rate >= 0) || !std::isfinite(injection_rate))
      bad("injection_rate", "finite and >= 0 m^2/s");
    if (!(bulk_modulus > 0) || !std::isfinite(bulk_modulus))
      bad("bulk_modulus", "finite and > 0 Pa");
    if (!(initial_volume >= 0) || !std::isfinite(initial_volume))
      bad("initial_volume", "finite and >= 0 m^2");
    if (!(max_pressure > 0)) bad("max_pressure", "> 0 Pa");
    if (!(stiffness_safety > 0 && stiffness_safety < 4)) bad("stiffness_safety", "in (0, 4)");
  }

  /// Without a measured network (the FluidLoading concept): nothing changes.
  void update(std::size_t, Scalar) noexcept {}

  /// Step n at time t with the network measured after the drift.
  void update(std::size_t n, Scalar t, const fluid_network<Scalar>& net) {
    network_ = net;
    const Scalar v_old = volume_, m_old = fluid_ + injected_;
    volume_ = initial_volume + net.total();
    if (n < balance_steps || balance_time < 0) {
      if (n >= balance_steps) balance_time = t;
      last_time_ = t;
      fluid_ = volume_;  // drained, or at p = 0 when the pump starts
      injected_ = 0;
      p_ = 0;
      return;
    }
    const Scalar dt = t - last_time_;
    injected_ += injection_rate * dt;  // Q may change between steps
    last_time_ = t;
    const Scalar m = fluid_ + injected_;
    if (!(volume_ > 0)) {
      p_ = max_pressure;
      return;
    }
    k_ = bulk_modulus;
    if (net.faces > 0 && net.face_inertia > 0 && dt > 0) {
      const Scalar ds = net.face_area / Scalar(net.faces);
      k_ = std::min(
          k_, stiffness_safety * net.face_inertia * volume_ / (Scalar(net.faces) * ds * dt * dt));
    }
    if (p_ > 0 && v_old > 0 && m_old > 0)
      p_ += k_ * (std::log(m / m_old) - std::log(volume_ / v_old));
    else
      p_ = m >= volume_ ? k_ * std::log(m / volume_) : Scalar(0);
    p_ = std::clamp(p_, Scalar(0), max_pressure);
  }

  [[nodiscard]] Scalar pressure() const noexcept { return p_; }
  template <class Vector>
  [[nodiscard]] Scalar pressure_at(std::size_t, const Vector&) const noexcept {
    return p_;
  }

  /// The volume pumped in since the balance, m^2.
  [[nodiscard]] Scalar injected_volume() const noexcept { return injected_; }
  /// The network's volume at the last update, m^2.
  [[nodiscard]] Scalar network_volume() const noexcept { return volume_; }
  /// The volume the fluid occupies, m^2: the network's while it is full (p > 0), the fluid's
  /// own M while part of the network is dry (p = 0, M < V).
  [[nodiscard]] Scalar fluid_volume() const noexcept {
    const Scalar m = fluid_ + injected_;
    return p_ > 0 || m >= volume_ ? volume_ : m;
  }
  /// The fluid bulk modulus the last step used (at most bulk_modulus; see above), Pa.
  [[nodiscard]] Scalar effective_bulk_modulus() const noexcept { return k_; }
  /// The network as last measured (cavities, crack opening, segments).
  [[nodiscard]] const fluid_network<Scalar>& network() const noexcept { return network_; }
  /// The fluid in the network at p = 0 when the pump started, m^2.
  [[nodiscard]] Scalar initial_fluid() const noexcept { return fluid_; }

  template <class V>
  void fields(V& v) {
    v("balance_time", balance_time), v("last_time", last_time_), v("fluid", fluid_);
    v("injected", injected_), v("network_volume", volume_), v("water_pressure", p_);
    v("effective_bulk_modulus", k_);
  }
  template <class V>
  void fields(V& v) const {
    v("balance_time", balance_time), v("last_time", last_time_), v("fluid", fluid_);
    v("injected", injected_), v("network_volume", volume_), v("water_pressure", p_);
    v("effective_bulk_modulus", k_);
  }

  Scalar balance_time = -1;  ///< when the pump started, s (-1: not yet)

 private:
  Scalar fluid_ = 0, injected_ = 0, volume_ = 0, p_ = 0, last_time_ = 0, k_ = 0;
  fluid_network<Scalar> network_{};
};

static_assert(FluidLoading<volume_controlled_loading<double>>);
static_assert(NetworkFluidLoading<volume_controlled_loading<double>>);

}  // namespace iksph
