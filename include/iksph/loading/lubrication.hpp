// Lubrication flow along fractures (issue #17 item 2): the fluid in a fracture network as a graph
// of nodes (water particles, a well) joined by edges, each node with its own pressure; flow along
// an edge by the cubic law, q = -(w^3 / (12 mu_f)) dp/ds, the fluid compressible with bulk
// modulus K_f. The step is implicit (backward Euler): water in a 0.1 mm slot diffuses pressure at
// D = K_f w^2 / (12 mu_f) ~ 2e3 m^2/s, which an explicit step of the solid (1e-7 s at dx = 1 mm)
// would need 1e4 sub-steps to carry.
//
// The state of a node is its fluid content M_i (the fluid's volume at p = 0, m^2 per unit
// thickness in 2D, m^3 in 3D) and its volume V_i = max(w_i, w_min) ds_i. A node is full (M_i >=
// V_i) at the p_i >= 0 with M_i = V_i e^{p_i / K_f} + A_i p_i (a constant bulk modulus, d rho /
// rho = dp / K_f, as in loading/volume_control.hpp, and an optional storage A_i), or part-filled
// (M_i < V_i) at p_i = 0: a fluid lag, the dry
// part of a crack that opens faster than fluid arrives. Fluxes are antisymmetric, so the step
// conserves the total content exactly: sum M_i changes only by the sources and the flow from the
// prescribed-pressure nodes.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace iksph {

/// A fluid network as a graph. Nodes carry a storage length ds (the face length a node stands
/// for, m; in 3D its face area, m^2), an aperture w (m), a source (volume rate, m^2/s per unit
/// thickness in 2D, m^3/s in 3D), and either a fluid content (free nodes) or a prescribed pressure
/// (`fixed`, e.g. a well held at a pressure). Edges join two nodes a distance apart.
template <std::floating_point Scalar = double>
struct flow_graph {
  struct edge {
    std::size_t a, b;
    Scalar distance;  ///< m, > 0
  };
  std::vector<Scalar> storage_length;
  std::vector<Scalar> aperture;
  std::vector<Scalar> source;
  std::vector<Scalar> content;   ///< M_i, m^2 (free nodes)
  std::vector<Scalar> pressure;  ///< p_i, Pa (prescribed for fixed nodes, solved otherwise)
  std::vector<std::uint8_t> fixed;
  /// Per node, m^2/Pa (2D; m^3/Pa in 3D), >= 0: a storage A_i in addition to the fluid's own
  /// compressibility, M_i = V_i e^{p_i / K_f} + A_i p_i (empty: none). A coupled model adds it
  /// where an explicit solid step could not carry water's stiffness (loading/cubic_law_loading).
  std::vector<Scalar> storage;
  std::vector<edge> edges;
  /// Per node, m (empty: none): a floor on the aperture the node's links carry flow with (not on
  /// its volume). A coupled model sets it where a numerical storage would otherwise make a node
  /// slower than the step (cubic_law_loading::storage_lag_floor).
  std::vector<Scalar> hydraulic_floor;
  /// The flow's width across an edge: 1 (per unit thickness) in 2D, the face width in 3D, m.
  Scalar face_width = 1;

  [[nodiscard]] std::size_t size() const noexcept { return storage_length.size(); }

  /// Adds a free node, empty (M = 0, p = 0) unless `content` is given; returns its index.
  std::size_t add_node(Scalar ds, Scalar w, Scalar m = 0) {
    storage_length.push_back(ds), aperture.push_back(w), source.push_back(0);
    content.push_back(m), pressure.push_back(0), fixed.push_back(0);
    return size() - 1;
  }
  /// Adds a node held at pressure p (its content is not tracked); returns its index.
  std::size_t add_fixed_node(Scalar ds, Scalar w, Scalar p) {
    const std::size_t k = add_node(ds, w);
    pressure[k] = p, fixed[k] = 1;
    return k;
  }
  void connect(std::size_t a, std::size_t b, Scalar distance) {
    if (a >= size() || b >= size() || a == b || !(distance > 0))
      throw std::invalid_argument("flow_graph::connect: nodes " + std::to_string(a) + ", " +
                                  std::to_string(b) + " (of " + std::to_string(size()) +
                                  ") must be distinct and the distance > 0 m");
    edges.push_back({a, b, distance});
  }
};

/// What one flow step did.
template <std::floating_point Scalar = double>
struct flow_step_report {
  std::size_t full = 0;         ///< free nodes full of fluid (p >= 0 from the content)
  std::size_t part_filled = 0;  ///< free nodes part-filled (p = 0: the lag)
  std::size_t active_set_iterations = 0;
  Scalar inflow = 0;  ///< volume in from the fixed nodes and the sources over the step, m^2
};

/// The cubic law, implicit in time. `step(g, dt)` advances the graph's pressures and contents over
/// dt to the volumes of its current apertures (set them from the solid's motion first): for every
/// full node
///     V_i^{n+1} exp(p_i / K_f) + A_i p_i = M_i^n + dt (sum_j T_ij (p_j - p_i) + s_i),
/// T_ij = face_width / (12 mu_f d_ij) * 2 w_i^3 w_j^3 / (w_i^3 + w_j^3) (the two half-edges in
/// series, apertures at least w_min), a symmetric positive-definite system (Eigen's sparse LDLT);
/// (Newton on the exponential), part-filled nodes held at p = 0 and gaining the flow; nodes change
/// between full and part-filled (an active set) until none disagrees with its content.
template <std::floating_point Scalar = double>
struct cubic_law_flow {
  Scalar viscosity = 1e-3;      ///< mu_f, Pa s (water), > 0
  Scalar bulk_modulus = 2.2e9;  ///< K_f, Pa (water), > 0
  /// The residual hydraulic aperture of a closed fracture, m (> 0): a node's aperture is at least
  /// this, so a closed crack still conducts and stores a little.
  Scalar min_aperture = 1e-6;
  std::size_t max_active_set_iterations = 50;
  /// Newton on the fluid's law stops when no full node's pressure changes by more than this
  /// fraction of its bulk modulus plus its pressure (the solve's round-off is ~1e-13 of p).
  Scalar newton_tolerance = 1e-10;

  void validate() const {
    auto bad = [](const char* field, const char* allowed) {
      throw std::invalid_argument(std::string("cubic_law_flow: '") + field + "' must be " +
                                  allowed);
    };
    if (!(viscosity > 0) || !std::isfinite(viscosity)) bad("viscosity", "finite and > 0 Pa s");
    if (!(bulk_modulus > 0) || !std::isfinite(bulk_modulus))
      bad("bulk_modulus", "finite and > 0 Pa");
    if (!(min_aperture > 0) || !std::isfinite(min_aperture))
      bad("min_aperture", "finite and > 0 m");
    if (max_active_set_iterations == 0) bad("max_active_set_iterations", ">= 1");
    if (!(newton_tolerance > 0 && newton_tolerance < 1)) bad("newton_tolerance", "in (0, 1)");
  }

  [[nodiscard]] Scalar aperture(Scalar w) const noexcept { return std::max(w, min_aperture); }

  /// T_ij of an edge (m^2 / (Pa s) in 2D per unit thickness).
  [[nodiscard]] Scalar transmissibility(const flow_graph<Scalar>& g,
                                        const typename flow_graph<Scalar>::edge& e) const {
    Scalar wa = aperture(g.aperture[e.a]), wb = aperture(g.aperture[e.b]);
    if (!g.hydraulic_floor.empty())
      wa = std::max(wa, g.hydraulic_floor[e.a]), wb = std::max(wb, g.hydraulic_floor[e.b]);
    const Scalar a3 = wa * wa * wa, b3 = wb * wb * wb;
    return g.face_width * 2 * a3 * b3 / ((a3 + b3) * 12 * viscosity * e.distance);
  }

  /// V_i = max(w_i, w_min) ds_i for every node.
  [[nodiscard]] std::vector<Scalar> volumes(const flow_graph<Scalar>& g) const {
    std::vector<Scalar> v(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) v[i] = aperture(g.aperture[i]) * g.storage_length[i];
    return v;
  }

  /// The total fluid content of the free nodes, m^2.
  [[nodiscard]] static Scalar total_content(const flow_graph<Scalar>& g) {
    Scalar m = 0;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (!g.fixed[i]) m += g.content[i];
    return m;
  }

  /// Sets every free node's content to hold its current pressure in its current volume (for a
  /// graph set up from pressures).
  void fill_from_pressure(flow_graph<Scalar>& g) const {
    const auto v = volumes(g);
    for (std::size_t i = 0; i < g.size(); ++i)
      if (!g.fixed[i])
        g.content[i] = v[i] * std::exp(std::max(Scalar(0), g.pressure[i]) / bulk_modulus) +
                       extra(g, i) * std::max(Scalar(0), g.pressure[i]);
  }

  flow_step_report<Scalar> step(flow_graph<Scalar>& g, Scalar dt) const {
    const std::size_t n = g.size();
    if (!(dt > 0)) throw std::invalid_argument("cubic_law_flow::step: dt must be > 0 s");
    const auto v = volumes(g);
    std::vector<Scalar> t(g.edges.size());
    for (std::size_t k = 0; k < g.edges.size(); ++k) t[k] = transmissibility(g, g.edges[k]);
    // Start from the last state: full where the content fills the new volume.
    std::vector<std::uint8_t> full(n, 0);
    if (!g.storage.empty() && g.storage.size() != n)
      throw std::invalid_argument(
          "cubic_law_flow::step: flow_graph::storage has " + std::to_string(g.storage.size()) +
          " entries (must be 0 or one per node, " + std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i) full[i] = !g.fixed[i] && g.content[i] >= v[i];
    flow_step_report<Scalar> rep;
    std::vector<std::ptrdiff_t> row(n);
    std::vector<Scalar> p(n), guess(n);
    for (std::size_t i = 0; i < n; ++i) guess[i] = std::max(Scalar(0), g.pressure[i]);
    for (;;) {
      ++rep.active_set_iterations;
      std::ptrdiff_t m = 0;
      for (std::size_t i = 0; i < n; ++i) row[i] = full[i] ? m++ : -1;
      for (std::size_t i = 0; i < n; ++i) p[i] = g.fixed[i] ? g.pressure[i] : Scalar(0);
      if (m > 0) solve_full(g, v, t, row, m, dt, guess, p);
      // Full nodes whose solution is suction drain to p = 0; part-filled ones that the flow
      // would overfill become full; Newton on the fluid's law until the pressures settle.
      const auto q = net_flows(g, t, p);
      bool changed = false;
      for (std::size_t i = 0; i < n; ++i) {
        if (g.fixed[i]) continue;
        if (full[i] && p[i] < 0) full[i] = 0, changed = true;
        if (!full[i] && g.content[i] + dt * q[i] > v[i]) full[i] = 1, changed = true;
        if (full[i] &&
            std::abs(p[i] - guess[i]) > newton_tolerance * (bulk_modulus + std::abs(p[i])))
          changed = true;
        guess[i] = std::max(Scalar(0), p[i]);
      }
      if (!changed) break;
      if (rep.active_set_iterations >= max_active_set_iterations)
        throw std::runtime_error(
            "cubic_law_flow::step: the full / part-filled sets and the pressures did not settle "
            "in " +
            std::to_string(max_active_set_iterations) +
            " iterations (raise 'max_active_set_iterations' or shorten the step)");
    }
    // Update the contents from the fluxes (antisymmetric: exact mass balance).
    std::vector<Scalar> dm(n, 0);
    for (std::size_t k = 0; k < g.edges.size(); ++k) {
      const auto& e = g.edges[k];
      const Scalar q = dt * t[k] * (p[e.b] - p[e.a]);  // into a
      dm[e.a] += q, dm[e.b] -= q;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (g.fixed[i]) {
        rep.inflow -= dm[i];
        continue;
      }
      rep.inflow += dt * g.source[i];
      g.content[i] += dm[i] + dt * g.source[i];
      g.pressure[i] = p[i];
      full[i] ? ++rep.full : ++rep.part_filled;
    }
    return rep;
  }

 private:
  [[nodiscard]] static Scalar extra(const flow_graph<Scalar>& g, std::size_t i) noexcept {
    return g.storage.empty() ? Scalar(0) : g.storage[i];
  }

  // The volume rate into every node at pressures p (sources included), m^2/s.
  [[nodiscard]] static std::vector<Scalar> net_flows(const flow_graph<Scalar>& g,
                                                     const std::vector<Scalar>& t,
                                                     const std::vector<Scalar>& p) {
    std::vector<Scalar> q(g.source);
    for (std::size_t k = 0; k < g.edges.size(); ++k) {
      const auto& e = g.edges[k];
      const Scalar f = t[k] * (p[e.b] - p[e.a]);
      q[e.a] += f, q[e.b] -= f;
    }
    return q;
  }

  // The full nodes' system, the fluid's law linearised about the guess p*_i (E_i = e^{p*_i / K}):
  //   ((V_i E_i / K + A_i) / dt + sum_j T_ij) p_i - sum_{j full} T_ij p_j
  //   = (M_i - V_i E_i (1 - p*_i / K)) / dt + s_i + sum_{j not full} T_ij p_j.
  void solve_full(const flow_graph<Scalar>& g, const std::vector<Scalar>& v,
                  const std::vector<Scalar>& t, const std::vector<std::ptrdiff_t>& row,
                  std::ptrdiff_t m, Scalar dt, const std::vector<Scalar>& guess,
                  std::vector<Scalar>& p) const {
    using sparse = Eigen::SparseMatrix<Scalar>;
    std::vector<Eigen::Triplet<Scalar>> trip;
    trip.reserve(std::size_t(m) + 4 * g.edges.size());
    Eigen::Matrix<Scalar, Eigen::Dynamic, 1> rhs(m);
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (row[i] < 0) continue;
      // V e^{p/K} linearised about the guess p*: V e^{p*/K} (1 + (p - p*) / K); plus A p.
      const Scalar k = bulk_modulus, ve = v[i] * std::exp(guess[i] / k);
      trip.emplace_back(row[i], row[i], (ve / k + extra(g, i)) / dt);
      rhs[row[i]] = (g.content[i] - ve * (1 - guess[i] / k)) / dt + g.source[i];
    }
    for (std::size_t k = 0; k < g.edges.size(); ++k) {
      const auto& e = g.edges[k];
      const std::ptrdiff_t ra = row[e.a], rb = row[e.b];
      if (ra >= 0) trip.emplace_back(ra, ra, t[k]);
      if (rb >= 0) trip.emplace_back(rb, rb, t[k]);
      if (ra >= 0 && rb >= 0) {
        trip.emplace_back(ra, rb, -t[k]), trip.emplace_back(rb, ra, -t[k]);
      } else if (ra >= 0) {
        rhs[ra] += t[k] * p[e.b];
      } else if (rb >= 0) {
        rhs[rb] += t[k] * p[e.a];
      }
    }
    sparse a(m, m);
    a.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<sparse> ldlt(a);
    if (ldlt.info() != Eigen::Success)
      throw std::runtime_error("cubic_law_flow::step: the flow system is singular");
    const Eigen::Matrix<Scalar, Eigen::Dynamic, 1> x = ldlt.solve(rhs);
    for (std::size_t i = 0; i < g.size(); ++i)
      if (row[i] >= 0) p[i] = x[row[i]];
  }
};

}  // namespace iksph
