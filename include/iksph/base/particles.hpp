// The particle state: structure-of-arrays fields of an SPH solid.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "iksph/base/types.hpp"

namespace iksph {

/// Bits of `particle_set::fixed`: velocity components held at zero.
enum fix_bits : std::uint8_t {
  fix_none = 0,
  fix_x = 1,
  fix_y = 2,
  fix_z = 4,
  fix_all = 7,
};

/// Particles of one solid body, stored field by field.
///
/// Particles `[0, n_real)` are integrated in time. Particles `[n_real, size())`
/// are boundary particles: they appear only as neighbours `j`, and a boundary
/// policy sets their motion and stress (e.g. a layer holding the confining
/// stress). Units are SI; in 2D (plane strain) masses are per unit thickness
/// (kg/m) and densities are kg/m^3 of the 3D material.
///
/// Stress is tension positive: sigma = -p I + tau. `tau` is the in-plane
/// deviatoric stress; in 2D `tau_zz` carries the out-of-plane deviatoric
/// component of plane strain (empty in 3D).
template <int Dim, class Scalar = double>
  requires SpatialDimension<Dim>
struct particle_set {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  using vector_type = vector_t<Scalar, Dim>;
  using tensor_type = tensor_t<Scalar, Dim>;

  std::vector<vector_type> x;       ///< position, m
  std::vector<vector_type> v;       ///< velocity, m/s
  std::vector<Scalar> mass;         ///< mass, kg (kg/m in 2D)
  std::vector<Scalar> rho;          ///< density, kg/m^3
  std::vector<Scalar> p;            ///< pressure (compression positive), Pa
  std::vector<tensor_type> tau;     ///< deviatoric stress, Pa
  std::vector<Scalar> tau_zz;       ///< out-of-plane deviatoric stress (2D only), Pa
  std::vector<Scalar> e;            ///< specific internal energy, J/kg
  std::vector<std::uint8_t> fixed;  ///< fix_bits: velocity components held at 0
  std::vector<std::uint8_t> state;  ///< particle_state (iksph/base/state.hpp): 0 intact
  std::vector<vector_type> x0;      ///< reference (initial) position, m
  std::size_t n_real = 0;           ///< number of integrated particles

  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }

  /// Visits every per-particle field by name (base/hooks.hpp), for checkpoints; `n_real` is
  /// fixed when the set is built and not visited.
  template <class V>
  void fields(V& vis) {
    visit(*this, vis);
  }
  template <class V>
  void fields(V& vis) const {
    visit(*this, vis);
  }
  [[nodiscard]] std::size_t boundary_count() const noexcept { return size() - n_real; }

  /// Appends one particle at rest, stress free, at density `rho0`.
  /// Real particles must be added before boundary particles.
  /// Reserves room for `n` particles in every field (no reallocation while adding them).
  void reserve(std::size_t n) {
    x.reserve(n), v.reserve(n), mass.reserve(n), rho.reserve(n), p.reserve(n), tau.reserve(n);
    tau_zz.reserve(Dim == 2 ? n : 0), e.reserve(n), fixed.reserve(n), state.reserve(n);
    x0.reserve(n);
  }

  void add(const vector_type& pos, Scalar particle_mass, Scalar rho0, bool boundary = false) {
    if (!boundary && n_real != size())
      throw std::logic_error("particle_set::add: real particles must precede boundary particles");
    x.push_back(pos);
    x0.push_back(pos);
    v.push_back(vector_type::Zero());
    mass.push_back(particle_mass);
    rho.push_back(rho0);
    p.push_back(Scalar(0));
    tau.push_back(tensor_type::Zero());
    if constexpr (Dim == 2) tau_zz.push_back(Scalar(0));
    e.push_back(Scalar(0));
    fixed.push_back(fix_none);
    state.push_back(0);
    if (!boundary) ++n_real;
  }

  /// Total stress (tension positive) of particle i, in-plane components.
  [[nodiscard]] tensor_type stress(std::size_t i) const {
    return tau[i] - p[i] * tensor_type::Identity();
  }

  /// Out-of-plane normal stress sigma_zz of plane strain (2D only).
  [[nodiscard]] Scalar stress_zz(std::size_t i) const requires(Dim == 2) {
    return tau_zz[i] - p[i];
  }

  /// Throws std::invalid_argument naming the first inconsistent field: every field must have
  /// size() entries, 1 <= n_real <= size(), mass and rho finite and > 0, x, x0, v, p, tau, e
  /// (and tau_zz) finite, fixed in [0, 7] (fix_bits), state in {0, 1, 2} and 0 (intact) for
  /// boundary particles.
  void validate() const {
    const std::size_t n = size();
    auto check = [n](std::size_t got, const char* field) {
      if (got != n)
        throw std::invalid_argument(std::string("particle_set: field '") + field + "' has " +
                                    std::to_string(got) + " entries, expected " +
                                    std::to_string(n));
    };
    check(v.size(), "v");
    check(mass.size(), "mass");
    check(rho.size(), "rho");
    check(p.size(), "p");
    check(tau.size(), "tau");
    check(e.size(), "e");
    check(fixed.size(), "fixed");
    check(state.size(), "state");
    check(x0.size(), "x0");
    if constexpr (Dim == 2) check(tau_zz.size(), "tau_zz");
    if (n_real == 0)
      throw std::invalid_argument(
          "particle_set: empty: no real particles (n_real = 0, at least 1 needed)");
    if (n_real > n) throw std::invalid_argument("particle_set: n_real exceeds the particle count");
    for (std::size_t i = 0; i < n; ++i) {
      if (!(mass[i] > 0) || !std::isfinite(mass[i]))
        throw std::invalid_argument(
            "particle_set: 'mass' must be finite and > 0 kg (kg/m in 2D) (particle " +
            std::to_string(i) + ")");
      if (!(rho[i] > 0) || !std::isfinite(rho[i]))
        throw std::invalid_argument("particle_set: 'rho' must be finite and > 0 kg/m^3 (particle " +
                                    std::to_string(i) + ")");
      if (state[i] > 2)
        throw std::invalid_argument(
            "particle_set: 'state' must be 0 (intact), 1 (damaged) or 2 "
            "(water) (particle " +
            std::to_string(i) + ")");
      if (i >= n_real && state[i] != 0)
        throw std::invalid_argument("particle_set: boundary particles must be intact (particle " +
                                    std::to_string(i) + ")");
      if (!x[i].allFinite())
        throw std::invalid_argument("particle_set: 'x' is not finite (particle " +
                                    std::to_string(i) + ")");
      auto finite = [i](bool ok, const char* field) {
        if (!ok)
          throw std::invalid_argument(std::string("particle_set: '") + field +
                                      "' must be finite (particle " + std::to_string(i) + ")");
      };
      finite(x0[i].allFinite(), "x0");
      finite(v[i].allFinite(), "v");
      finite(std::isfinite(p[i]), "p");
      finite(tau[i].allFinite(), "tau");
      finite(std::isfinite(e[i]), "e");
      if constexpr (Dim == 2) finite(std::isfinite(tau_zz[i]), "tau_zz");
      if (fixed[i] > fix_all)
        throw std::invalid_argument(
            "particle_set: 'fixed' must be a combination of fix_bits in [0, 7] (particle " +
            std::to_string(i) + ")");
    }
  }

 private:
  template <class Self, class V>
  static void visit(Self& s, V& vis) {
    vis("x", s.x), vis("v", s.v), vis("mass", s.mass), vis("rho", s.rho), vis("p", s.p);
    vis("tau", s.tau), vis("tau_zz", s.tau_zz), vis("e", s.e), vis("fixed", s.fixed);
    vis("state", s.state), vis("x0", s.x0);
  }
};

}  // namespace iksph
