// Confining (prescribed) stress on the sides of a box through a layer of boundary particles.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "iksph/base/particles.hpp"
#include "iksph/base/types.hpp"
#include "iksph/boundary/concept.hpp"

namespace iksph {

/// The velocity a stress layer gives its boundary particles (the velocity their real
/// neighbours' velocity gradients see).
enum class layer_velocity {
  /// v_g = v_q + L_q (x_g - x_q): a locally homogeneous deformation around the partner q, with
  /// L_q of the previous velocity-gradient pass (the default; the paper cases use it).
  extrapolated,
  /// v_g = v_q: the boundary particle translates with its partner.
  partner,
  /// v_g = 0: the layer does not move (a rigid wall carrying the far-field stress; the sides are
  /// then clamped, not traction loaded). No growing mode from round-off; at the paper's
  /// stresses a finite perturbation still grows unless the Config has hourglass control
  /// (ganzenmueller_hourglass): docs/stability.md, "The undamped stress layer".
  at_rest,
};

/// A layer of boundary particles, at least one kernel support thick, outside
/// the sides of a box. Each boundary particle follows one "partner" real
/// particle on the nearest side (moving with the partner's local velocity
/// gradient) and
/// carries the far-field stress tensor sigma_far (tension positive), so the
/// ordinary SPH sums transmit the traction sigma_far . n and the kernel is not
/// truncated at the sides (after Douillet-Grellier et al., Comput. Part.
/// Mech. 2017). The stress is ramped linearly from 0 over `ramp_steps` steps
/// (the in-situ stress balance of the paper), then held.
///
/// Build one with `iksph::scene::add_stress_layer` (iksph/scene/block.hpp).
///
/// Known limitation (docs/status.md, open problem 1; docs/stability.md, "The undamped stress
/// layer"): the layer is not energy conserving. A boundary particle's velocity enters the
/// velocity gradient (hence the stress power) of its real neighbours, but no force acts back
/// on the particle it follows: the work sum_ig m_i m_g v_g . (sigma_i / rho_i^2) grad W_ig has
/// no reaction and feeds a growing mode. Measured (20 x 20 block of the paper's rock, dx =
/// 1 cm, 10/15 MPa in-situ stress, started in equilibrium, undamped, C = 0.3; amplitude growth
/// rate): 5.2e3 1/s with the default `layer_velocity::extrapolated`, 1.0e3 1/s with
/// `layer_velocity::partner`, none measurable from round-off with `layer_velocity::at_rest`
/// (KE / strain energy 2e-13 after 1e5 steps; with hourglass control 7e-19, and a perturbed
/// block's energy drifts 8.4e-5: tests/stability/test_confined_energy.cpp). The density copy,
/// the boundary positions and the fixed boundary stress are not the cause (switching each
/// leaves the rate unchanged).
/// Quasi-static runs must use damping (kick_drift_kick's gamma) or artificial viscosity, as
/// every validation case does.
template <int Dim, class Scalar = double>
  requires SpatialDimension<Dim>
struct stress_layer {
  static constexpr bool enabled = true;
  using tensor_type = tensor_t<Scalar, Dim>;
  using vector_type = vector_t<Scalar, Dim>;

  tensor_type sigma_far = tensor_type::Zero();  ///< far-field stress, Pa, tension positive
  std::size_t ramp_steps = 0;                   ///< steps of the linear ramp (0: applied at once)
  std::vector<index_type> partner;  ///< real particle followed by each boundary particle
  /// Optional stress of each boundary particle (Pa, tension positive),
  /// replacing sigma_far where non-empty: e.g. a closed-form field, so that a
  /// finite plate reproduces an infinite-plate solution. Ramped like sigma_far.
  std::vector<tensor_type> sigma_particle;
  /// What velocity the boundary particles get (see layer_velocity).
  layer_velocity velocity = layer_velocity::extrapolated;

  /// Ramp factor at step n: n / ramp_steps, capped at 1.
  [[nodiscard]] Scalar ramp(std::size_t n) const {
    return ramp_steps == 0 || n >= ramp_steps ? Scalar(1) : Scalar(n) / Scalar(ramp_steps);
  }
  /// Far-field stress in force at step n (after the ramp factor).
  [[nodiscard]] tensor_type stress_at(std::size_t n) const { return sigma_far * ramp(n); }

  /// Sets boundary particle g to follow its partner q with the velocity of a
  /// locally homogeneous deformation, v_g = v_q + L_q (x_g - x_q) (so the SPH
  /// velocity gradient at the sides is not truncated; or v_q, or 0, as `velocity` says), and
  /// to carry the far-field stress of step n. Positions are advanced by the stepper.
  template <class Particles, class Gradients>
  void apply(Particles& ps, const Gradients& grad_v, Scalar /*t*/, std::size_t n) const {
    const std::size_t nb = ps.boundary_count();
    if (partner.size() != nb)
      throw std::logic_error("stress_layer: partner list does not match the boundary particles");
    if (!sigma_particle.empty() && sigma_particle.size() != nb)
      throw std::logic_error("stress_layer: sigma_particle does not match the boundary particles");
    const Scalar f = ramp(n);
    for (std::size_t k = 0; k < nb; ++k) {
      const std::size_t g = ps.n_real + k;
      const index_type q = partner[k];
      const tensor_type s = f * (sigma_particle.empty() ? sigma_far : sigma_particle[k]);
      const Scalar p = -s.trace() / Dim;
      switch (velocity) {
        case layer_velocity::extrapolated:
          ps.v[g] = ps.v[q] + grad_v[q] * (ps.x[g] - ps.x[q]);
          break;
        case layer_velocity::partner:
          ps.v[g] = ps.v[q];
          break;
        case layer_velocity::at_rest:
          ps.v[g] = vector_type::Zero();
          break;
      }
      ps.rho[g] = ps.rho[q];
      ps.p[g] = p;
      ps.tau[g] = s + p * tensor_type::Identity();
    }
  }
};

}  // namespace iksph
