// Volume-controlled injection with lubrication flow along the fractures (issue #17 item 2): a
// fluid-loading model in which every water particle carries the pressure of its node of the
// fracture network's flow graph (core/network_volume.hpp, measure_topology), the pressures
// solved by the cubic law (loading/lubrication.hpp) from the nodes' fluid contents and the
// apertures the solid's motion gives them, the pump a source in the well.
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
#include "iksph/loading/lubrication.hpp"
#include "iksph/loading/volume_control.hpp"

namespace iksph {

/// Volume control with cubic-law flow. During the in-situ balance (`balance_steps`) the network
/// is drained (every node full at p = 0); from then on the pump adds Q dt per step at the well
/// (or, without a well, at the node of `source_particle`) and the fluid flows between linked
/// nodes by the cubic law. A particle that joins the water set brings an empty node (the fluid
/// lag): it stays at p = 0 until the flow fills it. The fluid belongs to the volume, not to the
/// particles: a node whose members change (a face-partner pair split or merged) or whose pair
/// closes or opens keeps their pressure, its surplus or deficit a uniform change of the rest of
/// its connected network's (`remap`, `remapped_volume()`). The fluid's content is conserved exactly
/// (`mass_balance_error()`).
///
/// **The stiffness an explicit solid step carries** (see volume_controlled_loading): each node's
/// fluid is a spring on its faces, of stiffness 1 / (V_i / K_f + A_i) per unit volume change,
/// which the step carries only if V_i / K_f + A_i >= N_i ds dt^2 / (stiffness_safety rho dx), N_i
/// its faces. The model adds the storage A_i (linear, M_i = V_i e^{p_i/K_f} + A_i p_i) that makes
/// it so, and reports the smallest effective bulk modulus V_i / (V_i / K_f + A_i)
/// (`min_bulk_modulus()`). (Lowering K_f itself instead would make a small closed node's
/// e^{p/K} storage absurd: at K = 6e5 Pa, p = 10 MPa needs M = 2e7 V.)
template <std::floating_point Scalar = double>
struct cubic_law_loading {
  using scalar_type = Scalar;
  static constexpr bool enabled = true;
  static constexpr bool wants_topology = true;  ///< the stepper measures the flow graph

  std::size_t balance_steps = 3000;  ///< in-situ stress balance at p = 0, steps
  Scalar injection_rate = 0;         ///< Q, m^2/s per unit thickness (2D), >= 0
  Scalar bulk_modulus = 2.2e9;       ///< K_f, Pa (water)
  Scalar viscosity = 1e-3;           ///< mu_f, Pa s (water)
  Scalar min_aperture = 1e-6;        ///< residual hydraulic aperture of a closed crack, m
  Scalar max_pressure = 1e12;        ///< Pa: the pump stops while the source is at it
  Scalar stiffness_safety = 0.25;    ///< of the explicit bound above, in (0, 4)
  /// When true, a node's links carry flow with at least the aperture that fills its capacity
  /// c = V / K_f + A through one link within a step, w_lag = (12 mu_f ds c / dt)^(1/3) (its
  /// volume keeps max(w, w_min) ds). The storage A is the explicit step's, not fluid: with a
  /// small w_min it gives closed and newly opened nodes time constants of tens of steps (about
  /// 75 on A1_pump at 100 x 100, w_min 1 um, mu 2e-7 Pa s), and a node pressure that lags its
  /// faces does work the volume does not pay for (docs/fluid.md: A1_pump with a body-fitted
  /// well, kinetic energy 42% of the injection work without, 3.7% with). Off by default: it
  /// speeds the flow into tight closed cracks beyond the cubic law at w_min.
  bool storage_lag_floor = false;
  /// Without a well, the water particle whose node the pump feeds (-1: the well).
  std::int64_t source_particle = -1;

  void validate() const {
    auto bad = [](const char* field, const std::string& allowed) {
      throw std::invalid_argument(std::string("cubic_law_loading: '") + field + "' must be " +
                                  allowed);
    };
    if (!(injection_rate >= 0) || !std::isfinite(injection_rate))
      bad("injection_rate", "finite and >= 0 m^2/s");
    if (!(max_pressure > 0)) bad("max_pressure", "> 0 Pa");
    if (!(stiffness_safety > 0 && stiffness_safety < 4)) bad("stiffness_safety", "in (0, 4)");
    if (source_particle < -1) bad("source_particle", "-1 (the well) or a particle index");
    flow().validate();
  }

  [[nodiscard]] cubic_law_flow<Scalar> flow() const {
    cubic_law_flow<Scalar> f;
    f.viscosity = viscosity, f.bulk_modulus = bulk_modulus, f.min_aperture = min_aperture;
    return f;
  }

  /// Without a measured network (the FluidLoading concept): nothing changes.
  void update(std::size_t, Scalar) noexcept {}

  /// Step n at time t with the network measured after the drift.
  void update(std::size_t n, Scalar t, const fluid_network<Scalar>& net) {
    const auto& topo = net.topology;
    network_.cavity = net.cavity, network_.opening = net.opening, network_.segments = net.segments;
    network_.faces = net.faces, network_.face_area = net.face_area;
    network_.face_inertia = net.face_inertia;
    const auto f = flow();
    flow_graph<Scalar> g;
    for (std::size_t k = 0; k < topo.nodes(); ++k)
      g.add_node(topo.storage_length[k], topo.aperture[k]);
    for (const auto& l : topo.links) g.connect(l.a, l.b, l.distance);
    std::vector<std::uint32_t> members(topo.nodes(), 0);
    if (!topo.particle.empty()) {
      const std::size_t need = std::size_t(topo.particle.back()) + 1;
      if (content_.size() < need)
        content_.resize(need, 0), pressure_.resize(need, 0), node_key_.resize(need, -1);
    }
    for (std::size_t k = 0; k < topo.particle.size(); ++k) {
      g.content[topo.node_of[k]] += content_[topo.particle[k]];
      ++members[topo.node_of[k]];
    }
    source_ = source_node(topo);
    const auto keys = node_keys(topo, members);  // for remap and store
    const auto v = f.volumes(g);
    volume_ = 0;
    for (const Scalar x : v) volume_ += x;
    if (n < balance_steps || balance_time < 0) {
      if (n >= balance_steps) balance_time = t;
      last_time_ = t;
      for (std::size_t k = 0; k < g.size(); ++k) g.content[k] = v[k], g.pressure[k] = 0;
      injected_ = 0;
      store(topo, g, v, members, keys);
      content0_ = content_total_;
      return;
    }
    const Scalar dt = t - last_time_;
    last_time_ = t;
    if (!(dt > 0)) return;
    const Scalar q = injection_rate > 0 && pressure() < max_pressure ? injection_rate : Scalar(0);
    if (q > 0 && source_ < 0)
      throw std::invalid_argument(
          "cubic_law_loading: 'injection_rate' > 0 needs a source: a well (contact set_cavity) "
          "or 'source_particle' naming a water particle (" +
          std::to_string(source_particle) + " is not)");
    if (q > 0) g.source[std::size_t(source_)] = q;
    // The explicit step's bound on each node's fluid stiffness: a storage A_k that makes
    // V_k / K_f + A_k at least N_k ds dt^2 / (safety rho dx).
    g.storage.assign(g.size(), Scalar(0));
    min_k_ = bulk_modulus;
    if (net.faces > 0 && net.face_inertia > 0) {
      const Scalar ds = net.face_area / Scalar(net.faces);
      for (std::size_t k = 0; k < g.size(); ++k) {
        if (topo.faces[k] == 0) continue;
        const Scalar need =
            Scalar(topo.faces[k]) * ds * dt * dt / (stiffness_safety * net.face_inertia);
        g.storage[k] = std::max(Scalar(0), need - v[k] / bulk_modulus);
        min_k_ = std::min(min_k_, v[k] / (v[k] / bulk_modulus + g.storage[k]));
      }
    }
    if (storage_lag_floor) {
      g.hydraulic_floor.assign(g.size(), Scalar(0));
      for (std::size_t k = 0; k < g.size(); ++k) {
        const Scalar c = compliance(g, v, k);
        // ds / face_width: the link's length over its width (dx / 1 in 2D, dx^2 / dx in 3D).
        g.hydraulic_floor[k] =
            std::cbrt(12 * viscosity * (topo.storage_length[k] / g.face_width) * c / dt);
      }
    }
    remap(topo, g, v, keys);
    const auto rep = f.step(g, dt);
    injected_ += rep.inflow;
    part_filled_ = rep.part_filled;
    store(topo, g, v, members, keys);
  }

  /// The pump's pressure: the source node's (the well's), or the highest when there is none, Pa.
  [[nodiscard]] Scalar pressure() const noexcept { return p_source_; }
  template <class Vector>
  [[nodiscard]] Scalar pressure_at(std::size_t j, const Vector&) const noexcept {
    return j < pressure_.size() ? pressure_[j] : Scalar(0);
  }

  /// The volume pumped in since the balance, m^2.
  [[nodiscard]] Scalar injected_volume() const noexcept { return injected_; }
  /// The network's volume (every node's max(w, w_min) ds), m^2.
  [[nodiscard]] Scalar network_volume() const noexcept { return volume_; }
  /// The volume the fluid occupies, m^2: every full node's, the part-filled nodes' contents.
  [[nodiscard]] Scalar fluid_volume() const noexcept { return occupied_; }
  /// The fluid's content (its volume at p = 0) when the pump started, m^2.
  [[nodiscard]] Scalar initial_content() const noexcept { return content0_; }
  /// The fluid's content (its volume at p = 0) gained since the pump started, m^2.
  [[nodiscard]] Scalar fluid_gained() const noexcept { return content_total_ - content0_; }
  /// |V_injected - content gained| / V_injected (0 before any injection).
  [[nodiscard]] Scalar mass_balance_error() const noexcept {
    return injected_ > 0 ? std::abs(injected_ - fluid_gained()) / injected_ : Scalar(0);
  }
  /// The fluid volume (content) moved by the remap of nodes whose members changed, summed over
  /// the run, m^2 (see remap).
  [[nodiscard]] Scalar remapped_volume() const noexcept { return remapped_; }
  /// The water particles the fluid fills: each node's members times min(1, content / volume),
  /// summed (the water set less its dry part, the lag).
  [[nodiscard]] Scalar filled_particles() const noexcept { return filled_; }
  /// Nodes part-filled at p = 0 in the last step (the dry part of the network: the lag).
  [[nodiscard]] std::size_t part_filled_nodes() const noexcept { return part_filled_; }
  /// The network as last measured (cavities, crack opening, segments; not its graph).
  [[nodiscard]] const fluid_network<Scalar>& network() const noexcept { return network_; }
  /// The smallest per-node effective bulk modulus V / (V / K_f + A) of the last step, Pa.
  [[nodiscard]] Scalar min_bulk_modulus() const noexcept { return min_k_; }

  template <class V>
  void fields(V& v) {
    fields_of(*this, v);
  }
  template <class V>
  void fields(V& v) const {
    fields_of(*this, v);
  }

  Scalar balance_time = -1;  ///< when the pump started, s (-1: not yet)

 private:
  template <class Self, class V>
  static void fields_of(Self& s, V& v) {
    v("balance_time", s.balance_time), v("last_time", s.last_time_), v("injected", s.injected_);
    v("content0", s.content0_), v("content_total", s.content_total_), v("volume", s.volume_);
    v("source_pressure", s.p_source_), v("min_bulk_modulus", s.min_k_);
    v("occupied", s.occupied_), v("filled", s.filled_);
    v("flow_content", s.content_, true), v("flow_pressure", s.pressure_, true);
    v("flow_node_key", s.node_key_, true), v("remapped", s.remapped_);
  }

  // A node's compliance V / K_f + A (m^2 per Pa in 2D): the fluid's and the step's storage. The
  // lag floor's capacity and remap's share of an imbalance.
  [[nodiscard]] Scalar compliance(const flow_graph<Scalar>& g, const std::vector<Scalar>& v,
                                  std::size_t i) const noexcept {
    return v[i] / bulk_modulus + (g.storage.empty() ? Scalar(0) : g.storage[i]);
  }

  // Each node's key: (its first member) * 2^21 + its size * 2 + 1 when it is open (its aperture
  // above 0), so a node whose members changed, or whose pair closed or opened, has another key.
  [[nodiscard]] static std::vector<std::int64_t> node_keys(
      const fluid_topology<Scalar>& topo, const std::vector<std::uint32_t>& members) {
    std::vector<std::int64_t> key(topo.nodes(), -1);
    for (std::size_t k = 0; k < topo.particle.size(); ++k) {
      const std::uint32_t node = topo.node_of[k];
      if (key[node] < 0)
        key[node] = std::int64_t(topo.particle[k]) * (std::int64_t(1) << 21) +
                    std::int64_t(members[node]) * 2 + (topo.aperture[node] > 0 ? 1 : 0);
    }
    return key;
  }

  // The fluid belongs to the volume, not to the particles. A node whose members changed (a
  // particle moved to another face-partner pair, two pairs merged or one split), or whose pair
  // closed or opened, would otherwise take its members' equal shares into a volume that need not
  // hold them: the share of an open pair moved into a closed one (V = w_min ds) is hundreds of
  // MPa there, and the open pair it left is half empty. So each changed node takes the content
  // that holds its returning members' mean pressure in its new volume (a node of new particles
  // only stays empty: the lag; at p = 0 a node keeps what it brought, up to its volume), and the
  // imbalance E of its connected component (what the changed nodes brought less what they take)
  // is a uniform change of the component's pressure, shared by compliance V / K_f + A (the flow
  // that would equalise it): a surplus (a closure, a share moved into a smaller node) raises the
  // unchanged nodes (or, without any, the changed ones); a deficit (a pair that opened, a share
  // moved out) lowers every node of the component alike, none below full at p = 0 (bisection); a
  // deficit larger than all the compressed fluid leaves the changed nodes short (part-filled,
  // until the flow fills them). Content is conserved exactly; the volume moved is
  // `remapped_volume()`.
  void remap(const fluid_topology<Scalar>& topo, flow_graph<Scalar>& g,
             const std::vector<Scalar>& v, const std::vector<std::int64_t>& keys) {
    const std::size_t n = g.size();
    if (n == 0) return;
    std::vector<std::uint8_t> changed(n, 0);
    std::vector<Scalar> p_old(n, 0);
    std::vector<std::uint32_t> old(n, 0);
    bool any = false;
    for (std::size_t k = 0; k < topo.particle.size(); ++k) {
      const std::size_t j = topo.particle[k], node = topo.node_of[k];
      if (node_key_[j] < 0) continue;
      ++old[node], p_old[node] += pressure_[j];
      if (node_key_[j] != keys[node]) changed[node] = 1, any = true;
    }
    if (!any) return;  // new particles alone change nothing: their nodes start empty
    std::vector<std::uint32_t> root(n);  // connected components (union-find over the links)
    for (std::size_t i = 0; i < n; ++i) root[i] = std::uint32_t(i);
    auto find = [&](std::uint32_t i) {
      while (root[i] != i) i = root[i] = root[root[i]];
      return i;
    };
    for (const auto& e : g.edges) root[find(std::uint32_t(e.a))] = find(std::uint32_t(e.b));
    auto storage = [&](std::size_t i) { return g.storage.empty() ? Scalar(0) : g.storage[i]; };
    auto compliance = [&](std::size_t i) { return this->compliance(g, v, i); };
    std::vector<Scalar> imbalance(n, 0), c_same(n, 0), c_changed(n, 0), before(g.content);
    std::vector<std::uint8_t> touched(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (g.fixed[i]) continue;
      const std::uint32_t r = find(std::uint32_t(i));
      if (!changed[i]) {
        c_same[r] += compliance(i);
        continue;
      }
      touched[r] = 1;
      c_changed[r] += compliance(i);
      const Scalar p = std::max(Scalar(0), p_old[i] / Scalar(old[i]));
      const Scalar target =
          p > 0 ? v[i] * std::exp(p / bulk_modulus) + storage(i) * p : std::min(v[i], g.content[i]);
      imbalance[r] += g.content[i] - target;
      g.content[i] = target;
    }
    // Surpluses: a uniform rise of the unchanged nodes (or of the changed, without any).
    for (std::size_t i = 0; i < n; ++i) {
      if (g.fixed[i]) continue;
      const std::uint32_t r = find(std::uint32_t(i));
      if (!(imbalance[r] > 0)) continue;
      const bool to_same = c_same[r] > 0;
      if (to_same != bool(changed[i]))
        g.content[i] += imbalance[r] * compliance(i) / (to_same ? c_same[r] : c_changed[r]);
    }
    // Deficits: a uniform drop d of every node of the component, none below full at p = 0
    // (floor min(content, V)): sum_i max(floor_i, m_i - d c_i) = sum_i m_i - D, by bisection.
    std::vector<std::vector<std::size_t>> short_of(n);  // per short component, its nodes
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t r = find(std::uint32_t(i));
      if (!g.fixed[i] && touched[r] && imbalance[r] < 0) short_of[r].push_back(i);
    }
    for (std::size_t r = 0; r < n; ++r) {
      const auto& nodes = short_of[r];
      if (nodes.empty()) continue;
      Scalar room = 0, d_max = 0;
      for (const std::size_t i : nodes) {
        const Scalar floor = std::min(g.content[i], v[i]), c = compliance(i);
        room += g.content[i] - floor;
        if (c > 0) d_max = std::max(d_max, (g.content[i] - floor) / c);
      }
      const Scalar need = -imbalance[r];
      if (need >= room) {  // all the compressed fluid, and the changed nodes short of the rest
        const Scalar missing = need - room;
        Scalar held = 0;
        for (const std::size_t i : nodes) {
          g.content[i] = std::min(g.content[i], v[i]);
          if (changed[i]) held += g.content[i];
        }
        const Scalar keep = held > missing ? 1 - missing / held : Scalar(0);
        for (const std::size_t i : nodes)
          if (changed[i]) g.content[i] *= keep;
        continue;
      }
      auto drained = [&](Scalar d) {
        Scalar out = 0;
        for (const std::size_t i : nodes)
          out += g.content[i] -
                 std::max(std::min(g.content[i], v[i]), g.content[i] - d * compliance(i));
        return out;
      };  // nondecreasing in d; drained(d_max) = room > need
      Scalar lo = 0, hi = d_max;
      for (int it = 0; it < 60; ++it) {
        const Scalar mid = (lo + hi) / 2;
        (drained(mid) < need ? lo : hi) = mid;
      }
      std::vector<Scalar> taken(nodes.size());
      Scalar out = 0;
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        const std::size_t i = nodes[k];
        const Scalar floor = std::min(g.content[i], v[i]);
        taken[k] = g.content[i] - std::max(floor, g.content[i] - hi * compliance(i));
        out += taken[k];
      }
      // The bisection's last bit (out >= need) back in proportion: exact content.
      const Scalar scale = out > 0 ? need / out : Scalar(0);
      for (std::size_t k = 0; k < nodes.size(); ++k) g.content[nodes[k]] -= taken[k] * scale;
    }
    for (std::size_t i = 0; i < n; ++i) remapped_ += std::abs(g.content[i] - before[i]) / 2;
  }

  [[nodiscard]] std::int64_t source_node(const fluid_topology<Scalar>& topo) const {
    if (source_particle < 0) return topo.cavity;
    const auto it = std::lower_bound(topo.particle.begin(), topo.particle.end(),
                                     static_cast<index_type>(source_particle));
    if (it == topo.particle.end() || *it != static_cast<index_type>(source_particle)) return -1;
    return topo.node_of[std::size_t(it - topo.particle.begin())];
  }

  // Back to the particles: each its node's pressure and an equal share of its content.
  void store(const fluid_topology<Scalar>& topo, const flow_graph<Scalar>& g,
             const std::vector<Scalar>& v, const std::vector<std::uint32_t>& members,
             const std::vector<std::int64_t>& keys) {
    std::fill(content_.begin(), content_.end(), Scalar(0));
    std::fill(pressure_.begin(), pressure_.end(), Scalar(0));
    std::fill(node_key_.begin(), node_key_.end(), std::int64_t(-1));
    content_total_ = occupied_ = filled_ = 0;
    for (std::size_t k = 0; k < g.size(); ++k) {
      content_total_ += g.content[k], occupied_ += std::min(g.content[k], v[k]);
      if (v[k] > 0) filled_ += Scalar(members[k]) * std::min(Scalar(1), g.content[k] / v[k]);
    }
    for (std::size_t k = 0; k < topo.particle.size(); ++k) {
      const std::uint32_t node = topo.node_of[k];
      content_[topo.particle[k]] = g.content[node] / Scalar(members[node]);
      pressure_[topo.particle[k]] = g.pressure[node];
    }
    // Each particle's node key, for the next step's remap.
    for (std::size_t k = 0; k < topo.particle.size(); ++k)
      node_key_[topo.particle[k]] = keys[topo.node_of[k]];
    p_source_ = 0;
    if (source_ >= 0)
      p_source_ = g.pressure[std::size_t(source_)];
    else
      for (std::size_t k = 0; k < g.size(); ++k) p_source_ = std::max(p_source_, g.pressure[k]);
  }

  Scalar injected_ = 0, volume_ = 0, content0_ = 0, content_total_ = 0, p_source_ = 0;
  Scalar occupied_ = 0;
  Scalar last_time_ = 0, min_k_ = 0;
  Scalar remapped_ = 0, filled_ = 0;
  std::size_t part_filled_ = 0;
  std::int64_t source_ = -1;
  std::vector<Scalar> content_, pressure_;
  std::vector<std::int64_t> node_key_;  ///< per particle: its node's key (node_keys), -1: none
  fluid_network<Scalar> network_{};
};

static_assert(FluidLoading<cubic_law_loading<double>>);
static_assert(NetworkFluidLoading<cubic_law_loading<double>>);

}  // namespace iksph
