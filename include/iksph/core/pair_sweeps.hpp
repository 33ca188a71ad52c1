// The two pair sums of a step over a "clean" row: no failed neighbour and no cut pair, the case
// of almost every particle away from cracks: no state checks, raw coefficient arrays, scalar
// accumulators that stay in registers. Measured on this project's AMD EPYC machine
// (docs/performance.md): vectorising across neighbours (`omp simd`, gathers) and staging the
// divisions into contiguous chunks were both slower or no faster; rows are ~24 entries.
//
// Skin entries (beyond the support: g_ij = 0, about 4 of 24 on the paper's lattice) are skipped
// in the momentum sweep (g_ij from the cache) and computed with g_ij = 0 in the velocity-gradient
// sweep. Neither changes a result bit: with finite data such an entry adds +0 or -0 to each row
// sum, and a sum that starts at +0 is never -0 (x + -0 = x, and +0 + -0 = +0), so the sums are
// unchanged. For the same reason a pair's own sums (r^2, v_ij . dx, the stress times grad W) start
// at their first term rather than at 0 + it: only the sign of a zero can differ, and that cannot
// reach a row sum (nor r^2, a sum of squares); GCC 12 then emits 4 adds fewer per momentum entry in
// 2D.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "iksph/base/neighbour_list.hpp"
#include "iksph/base/openmp.hpp"
#include "iksph/base/types.hpp"

namespace iksph::detail {

/// What the two pair passes of a step share: (1/r) dW/dr per neighbour-list entry, written by
/// the velocity-gradient pass and read by the momentum pass at the same positions (a drift makes
/// it stale), and per real particle whether its row is clean: the particle and all its listed
/// neighbours intact and no pair cut. G = float: 4 B per entry; both passes use the rounded
/// value, so the pair sums stay consistent (the rounding is 6e-8 relative).
template <class G>
struct pair_cache {
  std::vector<G> g;                 ///< per list entry; 0 outside the support
  std::vector<std::uint8_t> clean;  ///< per real particle (only with particle states)
  bool valid = false;               ///< g matches the current positions

  /// Clean flags from `intact(j)` (true for boundary particles) and, when not null, the
  /// shielding weights aligned with nl.indices (1 = intact pair).
  template <class Intact>
  void refresh_clean(std::size_t n_real, const neighbour_list& nl, const Intact& intact,
                     const std::uint8_t* weights) {
    clean.resize(n_real);
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(n_real);
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t k = 0; k < nr; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      bool c = intact(static_cast<index_type>(i));
      for (std::size_t e = nl.offsets[i]; c && e < nl.offsets[i + 1]; ++e)
        c = intact(nl.indices[e]) && (weights == nullptr || weights[e] == 1);
      clean[i] = c;
    }
  }

  /// g of every entry from the positions `x` (when no velocity-gradient pass filled it).
  template <class Vector, class Gradient>
  void refresh_gradients(std::span<const Vector> x, std::size_t n_real, const neighbour_list& nl,
                         const Gradient& gradient) {
    g.resize(nl.pair_count());
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(n_real);
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t k = 0; k < nr; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      for (std::size_t e = nl.offsets[i]; e < nl.offsets[i + 1]; ++e)
        g[e] = static_cast<G>(gradient((x[i] - x[nl.indices[e]]).squaredNorm()));
    }
    valid = true;
  }
};

/// Read-only views of the per-particle arrays a pair sweep reads: coefficient d of particle j's
/// position is `x[Dim * j + d]`, entry (r, c) of its sigma B / rho^2 is `s[Dim * Dim * j + r +
/// Dim * c]` (Eigen's column-major order).
template <class Scalar, int Dim>
struct sweep_arrays {
  const Scalar* x = nullptr;     ///< positions, m
  const Scalar* v = nullptr;     ///< velocities, m/s
  const Scalar* vol = nullptr;   ///< volumes m / rho, m^Dim
  const Scalar* mass = nullptr;  ///< masses, kg
  const Scalar* rho = nullptr;   ///< densities, kg/m^Dim
  const Scalar* s = nullptr;     ///< sigma B / rho^2
};

/// Velocity-gradient sum of a clean row: a = sum_j (v_j - v_i) (V_j g_ij dx)^T and, when
/// `Moment`, m = -sum_j V_j g_ij dx dx^T (the correction's moment), with dx = x_i - x_j and
/// g_ij = (1/r) dW/dr from `gradient(r2)` (0 outside the support). Writes g_ij to `g_out[q]`
/// (rounded to G, the value both passes use). Skin entries run the full body: `gradient` tests
/// the support itself, and a second test here cost more than it saved (callgrind: 12.48 M
/// instructions with it, 12.38 M without, session 16); they add +-0 (top of file).
template <bool Moment, int Dim, class Scalar, class G, class Gradient>
void clean_velocity_gradient(const sweep_arrays<Scalar, Dim>& p, std::size_t i,
                             const index_type* row, std::size_t len, G* g_out,
                             const Gradient& gradient, tensor_t<Scalar, Dim>& a,
                             tensor_t<Scalar, Dim>& m) {
  Scalar xi[Dim], vi[Dim];
  for (int d = 0; d < Dim; ++d) xi[d] = p.x[Dim * i + d], vi[d] = p.v[Dim * i + d];
  // One accumulator per tensor entry (column-major): GCC keeps scalars in registers, not Eigen
  // objects (measured: the 2x2 sum went through the stack).
  Scalar a00 = 0, a10 = 0, a20 = 0, a01 = 0, a11 = 0, a21 = 0, a02 = 0, a12 = 0, a22 = 0;
  Scalar m00 = 0, m10 = 0, m20 = 0, m11 = 0, m21 = 0, m22 = 0;
  for (std::size_t q = 0; q < len; ++q) {
    const std::size_t j = row[q];
    Scalar dx[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d) {
      dx[d] = xi[d] - p.x[Dim * j + d];
      dv[d] = p.v[Dim * j + d] - vi[d];
    }
    Scalar r2 = dx[0] * dx[0];  // a pair sum starts at its first term (top of file)
    for (int d = 1; d < Dim; ++d) r2 += dx[d] * dx[d];
    const G gq = static_cast<G>(gradient(r2));
    g_out[q] = gq;
    const Scalar vg = p.vol[j] * static_cast<Scalar>(gq);
    const Scalar w0 = vg * dx[0], w1 = vg * dx[1], w2 = vg * dx[2];  // V_j grad W
    a00 += dv[0] * w0, a10 += dv[1] * w0, a01 += dv[0] * w1, a11 += dv[1] * w1;
    if constexpr (Dim == 3) {
      a20 += dv[2] * w0, a21 += dv[2] * w1, a02 += dv[0] * w2, a12 += dv[1] * w2;
      a22 += dv[2] * w2;
    }
    if constexpr (Moment) {
      m00 -= w0 * dx[0], m10 -= w1 * dx[0], m11 -= w1 * dx[1];
      if constexpr (Dim == 3) m20 -= w2 * dx[0], m21 -= w2 * dx[1], m22 -= w2 * dx[2];
    }
  }
  const Scalar av[9] = {a00, a10, a20, a01, a11, a21, a02, a12, a22};
  const Scalar mv[9] = {m00, m10, m20, m10, m11, m21, m20, m21, m22};
  for (int c = 0; c < Dim; ++c)
    for (int r = 0; r < Dim; ++r) {
      a(r, c) = av[r + 3 * c];
      if constexpr (Moment) m(r, c) = mv[r + 3 * c];
    }
}

/// How a row that is not clean treats failed neighbours and cut pairs (from the pair rule).
struct damaged_row_rule {
  bool failed_in_velocity_gradient;  ///< frozen ghosts: failed neighbours with their own velocity
  bool extrapolation;                ///< moving ghosts: failed neighbours and cut pairs in mg
  bool correction;                   ///< also the moment m of the intact neighbours
};

/// Velocity-gradient sums of a row that is not clean (i intact), with the same a, m as
/// clean_velocity_gradient: a failed neighbour (`failed(j)`) is left out, kept with its own
/// velocity, or - moving ghosts - adds to mg = -sum V_j g_ij dx dx^T; a pair whose shielding
/// weight (`weights`, aligned with the row; null without shielding) is not 1 is cut or, with
/// moving ghosts, also goes to mg. Returns whether any moving ghost was found.
template <damaged_row_rule Rule, int Dim, class Scalar, class G, class Gradient, class Failed>
bool damaged_velocity_gradient(const sweep_arrays<Scalar, Dim>& p, std::size_t i,
                               const index_type* row, std::size_t len, G* g_out,
                               const Gradient& gradient, const Failed& failed_fn,
                               const std::uint8_t* weights, tensor_t<Scalar, Dim>& a,
                               tensor_t<Scalar, Dim>& m, tensor_t<Scalar, Dim>& mg) {
  using vector = vector_t<Scalar, Dim>;
  const auto at = [](const Scalar* base, std::size_t j) {
    return vector(Eigen::Map<const vector>(base + Dim * j));
  };
  const vector xi = at(p.x, i), vi = at(p.v, i);
  bool ghosts = false;
  for (std::size_t q = 0; q < len; ++q) {
    const index_type j = row[q];
    const vector dx = xi - at(p.x, j);
    const Scalar g = static_cast<Scalar>(g_out[q] = static_cast<G>(gradient(dx.squaredNorm())));
    if (g == 0) continue;  // outside the support
    bool failed = failed_fn(j);
    if (failed && !Rule.failed_in_velocity_gradient && !Rule.extrapolation) continue;
    if (weights != nullptr && weights[q] != 1 && !(failed = Rule.extrapolation))
      continue;  // a cut pair: no partner, or a moving ghost
    const vector vgw = (p.vol[j] * g) * dx;
    if (Rule.extrapolation && failed) {  // v_j = v_i + L_i (x_j - x_i): contributes L_i mg^T
      mg.noalias() -= vgw * dx.transpose();
      ghosts = true;
      continue;
    }
    a.noalias() += (at(p.v, j) - vi) * vgw.transpose();
    if constexpr (Rule.correction) m.noalias() -= vgw * dx.transpose();
  }
  return ghosts;
}

/// Momentum sum of a clean row: dv_i/dt = sum_j m_j ((s_i + s_j) - Pi_ij I) g_ij dx with the
/// cached g_ij; `heat` gets sum_j m_j Pi_ij v_ij . g_ij dx (0 without viscosity). `Viscous` is a
/// pair term with `viscous_pi(vr, r2, rho_bar)` (base/pair_term.hpp), or one whose `enabled` is
/// false.
template <class Viscous, int Dim, class Scalar, class G>
[[nodiscard]] vector_t<Scalar, Dim> clean_momentum(const sweep_arrays<Scalar, Dim>& p,
                                                   std::size_t i, const index_type* row,
                                                   std::size_t len, const G* g_row,
                                                   const Viscous& visc, Scalar& heat) {
  Scalar xi[Dim], vi[Dim], si[Dim * Dim];
  for (int d = 0; d < Dim; ++d) xi[d] = p.x[Dim * i + d], vi[d] = p.v[Dim * i + d];
  for (int k = 0; k < Dim * Dim; ++k) si[k] = p.s[Dim * Dim * i + k];
  const Scalar rho_i = p.rho[i];
  Scalar a0 = 0, a1 = 0, a2 = 0, hs = 0;
  for (std::size_t q = 0; q < len; ++q) {
    const std::size_t j = row[q];
    const Scalar g = static_cast<Scalar>(g_row[q]);
    if (g == 0) continue;  // skin: outside the support, adds exactly 0 (top of file)
    Scalar dx[3] = {0, 0, 0}, gw[3] = {0, 0, 0}, f[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d) dx[d] = xi[d] - p.x[Dim * j + d], gw[d] = g * dx[d];
    const Scalar* const sj = p.s + Dim * Dim * j;  // pair sums start at their first term
    for (int r = 0; r < Dim; ++r) {
      f[r] = (si[r] + sj[r]) * gw[0];
      for (int k = 1; k < Dim; ++k) f[r] += (si[r + Dim * k] + sj[r + Dim * k]) * gw[k];
    }
    if constexpr (Viscous::enabled) {
      Scalar vij[3] = {0, 0, 0};
      for (int d = 0; d < Dim; ++d) vij[d] = vi[d] - p.v[Dim * j + d];
      Scalar vr = vij[0] * dx[0], r2 = dx[0] * dx[0], vg = vij[0] * gw[0];
      for (int d = 1; d < Dim; ++d) {
        vr += vij[d] * dx[d], r2 += dx[d] * dx[d], vg += vij[d] * gw[d];
      }
      const Scalar pi = visc.viscous_pi(vr, r2, Scalar(0.5) * (rho_i + p.rho[j]));
      for (int d = 0; d < Dim; ++d) f[d] -= pi * gw[d];
      hs += p.mass[j] * pi * vg;
    }
    a0 += p.mass[j] * f[0], a1 += p.mass[j] * f[1], a2 += p.mass[j] * f[2];
  }
  heat = hs;
  vector_t<Scalar, Dim> acc;
  const Scalar av[3] = {a0, a1, a2};
  for (int d = 0; d < Dim; ++d) acc[d] = av[d];
  return acc;
}

}  // namespace iksph::detail
