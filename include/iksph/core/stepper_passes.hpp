// The two pair passes of iksph::stepper (core/stepper.hpp), defined out of the class: the
// velocity-gradient pass and the momentum sum of one row. stepper.hpp includes it at its end;
// including this file alone gives the same.
#pragma once

#include "iksph/core/stepper.hpp"

namespace iksph {

/// Velocity gradients L (and B) of the real particles from the current positions and velocities;
/// fills the kernel-gradient cache that the momentum pass at the same positions reads. Clean
/// rows take the branch-free sweep (core/pair_sweeps.hpp).
template <class Config>
void stepper<Config>::velocity_gradient_pass() {
  cache_.g.resize(nl_.pair_count());  // allocates only when the list grew
  const auto arrays = sweep_arrays();
  const auto gradient = [this](scalar_type r2) { return pair_gradient(r2); };
  const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(ps_.n_real);
  IKSPH_OMP_PARALLEL_FOR
  for (std::ptrdiff_t k = 0; k < nr; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const index_type* const row = nl_.indices.data() + nl_.offsets[i];
    pair_scalar* const g_row = cache_.g.data() + nl_.offsets[i];
    const std::size_t len = nl_.offsets[i + 1] - nl_.offsets[i];
    tensor_type a = tensor_type::Zero(), m = tensor_type::Zero();
    [[maybe_unused]] tensor_type mg = tensor_type::Zero();  // moment of failed neighbours
    [[maybe_unused]] bool ghosts = false;
    if (clean(i)) {
      detail::clean_velocity_gradient<has_correction>(arrays, i, row, len, g_row, gradient, a, m);
    } else {
      if (!tracker_type::intact(ps_, i)) {
        l_[i].setZero();
        continue;
      }
      constexpr detail::damaged_row_rule rule{pair_rule_type::failed_in_velocity_gradient,
                                              has_extrapolation, has_correction};
      ghosts = detail::damaged_velocity_gradient<rule>(
          arrays, i, row, len, g_row, gradient,
          [this](index_type j) { return j < ps_.n_real && !tracker_type::intact(ps_, j); },
          has_shielding ? tracker_.pair_weights().data() + nl_.offsets[i] : nullptr, a, m, mg);
    }
    // With moving ghosts L = a_int + L Mg^T: L = a_int C^T, C = (I - Mg)^-1 (bounded); with
    // correction, L (M_int + Mg)^T = a_int + L Mg^T: the correction over intact neighbours.
    if constexpr (has_correction) {
      b_[i] = pol_.correction.correction_matrix(m);
      l_[i].noalias() = a * b_[i].transpose();
    } else if constexpr (has_extrapolation) {
      b_[i] = ghosts ? detail::bounded_inverse<scalar_type, dimension>(tensor_type::Identity() - mg,
                                                                       scalar_type(0.5))
                     : tensor_type::Identity();
      l_[i].noalias() = a * b_[i].transpose();
    } else {
      l_[i] = a;
    }
  }
  cache_.valid = true;
}

/// Acceleration of real particle i (the momentum sum of its row); also its viscous heating rate.
template <class Config>
auto stepper<Config>::acceleration_of(std::size_t i) -> vector_type {
  if constexpr (!has_hourglass && !has_difference) {
    if (clean(i) && !artificial_stress_active()) {
      scalar_type heat = 0;
      const vector_type acc =
          detail::clean_momentum(sweep_arrays(), i, nl_.indices.data() + nl_.offsets[i],
                                 nl_.offsets[i + 1] - nl_.offsets[i],
                                 cache_.g.data() + nl_.offsets[i], pol_.viscosity, h_, c_, heat);
      if constexpr (has_energy && has_viscosity) heat_[i] = scalar_type(0.5) * heat;
      return acc + opt_.body_force;
    }
  }
  if constexpr (has_states)
    if (!tracker_type::intact(ps_, i)) return vector_type::Zero();  // xi_i = 0: frozen
  const vector_type xi = ps_.x[i], vi = ps_.v[i];
  const tensor_type si = s_rho2_[i];
  vector_type acc = vector_type::Zero();
  [[maybe_unused]] vector_type stress_sum = vector_type::Zero();  // difference form
  scalar_type heat = 0;
  const auto row = nl_(static_cast<index_type>(i));
  const pair_scalar* const g_row = cache_.g.data() + nl_.offsets[i];
  for (std::size_t q = 0; q < row.size(); ++q) {
    const scalar_type g = g_row[q];
    if (g == 0) continue;  // outside the support
    const index_type j = row[q];
    const vector_type dx = xi - ps_.x[j];
    const scalar_type r2 = dx.squaredNorm();
    const vector_type gw = g * dx;
    if constexpr (has_states) {
      if (j < ps_.n_real && !tracker_type::intact(ps_, j)) {
        const bool water =
            has_fluid && ps_.state[j] == static_cast<std::uint8_t>(particle_state::water);
        const vector_type f = detail::ghost_force<has_extrapolation>(
            ghost_matrix(i, si), gw, dx, r2, water ? p_l_ : scalar_type(0), ps_.rho[j]);
        acc.noalias() += ps_.mass[j] * f;
        continue;
      }
      if constexpr (has_shielding) {
        const std::uint8_t w = tracker_.pair_weights()[nl_.offsets[i] + q];
        if (has_extrapolation && has_fluid && w == 2)  // across a water-filled crack:
          acc.noalias() += ps_.mass[j] * detail::ghost_force<has_extrapolation>(
                                             ghost_matrix(i, si), gw, dx, r2, p_l_, ps_.rho[j]);
        if (w != 1) continue;  // the pair is cut
      }
    }
    [[maybe_unused]] const scalar_type r = std::sqrt(r2);
    vector_type f = vector_type::Zero();
    if constexpr (has_difference) {
      if constexpr (has_b)
        stress_sum.noalias() += vol_[j] * ((s_rho2_[j] - si) * (b_[i] * gw));
      else
        stress_sum.noalias() += vol_[j] * ((s_rho2_[j] - si) * gw);
      if constexpr (has_artificial_stress)
        f.noalias() += artificial_stress_factor(r) * ((r_[i] + r_[j]) * gw);
    } else {
      tensor_type t = si + s_rho2_[j];  // one 2x2 product per pair, artificial stress or not
      if constexpr (has_artificial_stress) t += artificial_stress_factor(r) * (r_[i] + r_[j]);
      f.noalias() = t * gw;
    }
    if constexpr (has_viscosity) {
      const vector_type vij = vi - ps_.v[j];
      const scalar_type pi =
          pol_.viscosity.pi(vij.dot(dx), r2, h_, c_, scalar_type(0.5) * (ps_.rho[i] + ps_.rho[j]));
      f -= pi * gw;
      if constexpr (has_energy) heat += ps_.mass[j] * pi * vij.dot(gw);
    }
    if constexpr (has_hourglass) {
      if (j < ps_.n_real) {
        const vector_type err = scalar_type(0.5) * (f_[i] + f_[j]) * (ps_.x0[j] - ps_.x0[i]) + dx;
        // m_j * k W e / (rho_i rho_j r^2) = k V_j W e / (rho_i r^2)
        f -= hg_k_ * pol_.kernel.value(r) / (ps_.rho[i] * ps_.rho[j] * r2) * err;
      }
    }
    acc.noalias() += ps_.mass[j] * f;
  }
  if constexpr (has_energy && has_viscosity) heat_[i] = scalar_type(0.5) * heat;
  if constexpr (has_difference) acc += stress_sum / ps_.rho[i];
  return acc + opt_.body_force;
}

}  // namespace iksph
