// A wrapper over any fracture criterion that judges a wall particle by the stress extrapolated to
// the wall it faces, not by its own stress half a spacing inside the material.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "iksph/base/principal.hpp"
#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"
#include "iksph/fracture/concept.hpp"

namespace iksph {

/// surface_extrapolated<Inner>: the criterion `Inner` (any FractureCriterion) evaluated, for a
/// particle next to a wall, on the stress extrapolated to that wall (a FieldCriterion:
/// fracture/concept.hpp).
///
/// Why: a particle of the first row sits half a spacing inside the material (the wall of a well
/// built of rings, a well or slit of water particles on the lattice). Where the stress
/// concentrates at a wall - the hoop stress at a borehole wall falls like a^2 / r^2 and
/// 3 a^4 / r^4 - the first row's stress is the closed form at r1 = a + dx/2, not at r = a, and a
/// local criterion breaks the well late by a first-order amount: Hubbert-Willis at r1 is 13%
/// above its value at the wall at a/dx = 8 (0/0 MPa far field), 22% for 15/5 MPa. Extrapolating
/// the stress linearly to the wall removes that first-order error (what is left is
/// O(dx^2 sigma'') from the curvature of the field).
///
/// What it does, for an intact real particle i:
/// - its wall side: n = the unit vector of sum_j w_j (x_j - x_i) over the failed neighbours j
///   within the kernel support (damaged or water particles: the ghost sites of a water-filled
///   well or fracture, or of a hole filled with stress-free ghosts), w = 1 - r / support;
/// - its stress gradient along n from a weighted least-squares linear fit over its intact real
///   neighbours within the support (same weights; exact for a linear field, one-sided at a wall);
/// - sigma_wall = sigma_i + depth * spacing * (n . grad) sigma, every component (sigma_zz too in
///   plane strain), and `inner` judges sigma_wall's principal stresses.
/// A particle with no failed neighbour, or whose fit is degenerate (fewer than Dim + 1
/// neighbours spread in every direction), is judged on its own stress. A free surface without
/// ghost sites (an empty hole) is not detected: fill it with stress-free ghosts
/// (particle_state::damaged), which the moving-ghost pair rule needs anyway.
///
/// `depth` (in spacings, default 0.5, allowed [0, 2]): where the wall lies beyond the particle;
/// 0 gives the inner criterion's verdicts unchanged. Off-wall particles cost nothing extra; a
/// wall particle one pass over its row.
///
/// Caution: at a crack tip every intact particle next to the crack faces it, so the wrapper also
/// extrapolates there (toward the crack): the tip then fails somewhat earlier than with the local
/// criterion. The paper preset keeps the local criterion.
template <class Inner>
  requires FractureCriterion<Inner>
struct surface_extrapolated {
  using scalar_type = typename Inner::scalar_type;
  using inner_type = Inner;
  static constexpr bool enabled = Inner::enabled;

  /// The inner criterion judged half a spacing beyond a wall particle.
  surface_extrapolated() = default;
  /// `criterion` judged `depth` spacings beyond a wall particle (in [0, 2]; 0 = local). Throws
  /// std::invalid_argument naming the field and its range.
  explicit surface_extrapolated(Inner criterion, scalar_type depth_spacings = scalar_type(0.5))
      : inner_(std::move(criterion)), depth_(depth_spacings) {
    if (!(depth_ >= 0 && depth_ <= 2))
      throw std::invalid_argument(
          "surface_extrapolated: 'depth' must lie in [0, 2] spacings (0.5: the first row of a "
          "wall)");
  }

  [[nodiscard]] const Inner& inner() const noexcept { return inner_; }
  [[nodiscard]] scalar_type depth() const noexcept { return depth_; }

  /// The inner criterion on a stress state (what a non-field caller gets).
  [[nodiscard]] failure_mode evaluate(scalar_type s1, scalar_type s2, scalar_type s3) const {
    return inner_.evaluate(s1, s2, s3);
  }

  template <int Dim>
  void prepare(const criterion_view<Dim, scalar_type>&) noexcept {}

  template <int Dim>
  [[nodiscard]] failure_mode evaluate_particle(const criterion_view<Dim, scalar_type>& v,
                                               std::size_t i) const {
    using vec = vector_t<scalar_type, Dim>;
    using mat = tensor_t<scalar_type, Dim>;
    const auto& ps = v.ps;
    const tensor_t<scalar_type, Dim> sigma = ps.stress(i);
    scalar_type zz = 0;
    if constexpr (Dim == 2) zz = ps.stress_zz(i);
    auto local = [&] {
      const auto s = principal_stresses<scalar_type, Dim>(sigma, zz);
      return inner_.evaluate(s[0], s[1], s[2]);
    };
    if (depth_ == 0) return local();
    const auto intact = static_cast<std::uint8_t>(particle_state::intact);
    const scalar_type R = v.support;
    // Most particles face no wall: one cheap scan of the row before any fit.
    bool faces_wall = false;
    for (const auto j : v.nl(static_cast<index_type>(i)))
      if (j < ps.n_real && ps.state[j] != intact && (ps.x[j] - ps.x[i]).squaredNorm() < R * R) {
        faces_wall = true;
        break;
      }
    if (!faces_wall) return local();
    constexpr int nc = Dim == 2 ? 4 : 6;  // stress components: xx yy xy [zz] | xx yy zz xy xz yz
    auto components = [&](std::size_t j) {
      std::array<scalar_type, nc> c{};
      const tensor_t<scalar_type, Dim> s = ps.stress(j);
      if constexpr (Dim == 2) {
        c = {s(0, 0), s(1, 1), s(0, 1), ps.stress_zz(j)};
      } else {
        c = {s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(0, 2), s(1, 2)};
      }
      return c;
    };
    const auto ci = components(i);
    vec n = vec::Zero();
    mat M = mat::Zero();
    std::array<vec, nc> b{};
    for (auto& bc : b) bc.setZero();
    int count = 0;
    for (const auto j : v.nl(static_cast<index_type>(i))) {
      if (j >= ps.n_real) continue;  // boundary layers: neither wall nor material of the fit
      const vec d = ps.x[j] - ps.x[i];
      const scalar_type r = d.norm();
      if (r >= R) continue;
      const scalar_type w = 1 - r / R;
      if (ps.state[j] != intact) {
        n += w * d;
        continue;
      }
      M += w * d * d.transpose();
      const auto cj = components(j);
      for (int c = 0; c < nc; ++c) b[c] += w * (cj[c] - ci[c]) * d;
      ++count;
    }
    const scalar_type nn = n.norm();
    if (nn == 0 || count < Dim + 1) return local();
    n /= nn;
    // Degenerate fit: the smallest eigenvalue of M far below the largest.
    const scalar_type tr = M.trace();
    if constexpr (Dim == 2) {
      const scalar_type det = M.determinant();
      if (!(det > scalar_type(1e-6) * tr * tr)) return local();
    } else {
      if (!(std::abs(M.determinant()) > scalar_type(1e-9) * tr * tr * tr)) return local();
    }
    // Directional derivative along n of each component: n . (M^-1 b_c) = (M^-1 n) . b_c.
    const vec q = M.ldlt().solve(n);
    const scalar_type step = depth_ * v.spacing;
    std::array<scalar_type, nc> cw{};
    for (int c = 0; c < nc; ++c) cw[c] = ci[c] + step * q.dot(b[c]);
    tensor_t<scalar_type, Dim> sw;
    scalar_type zw = 0;
    if constexpr (Dim == 2) {
      sw << cw[0], cw[2], cw[2], cw[1];
      zw = cw[3];
    } else {
      sw << cw[0], cw[3], cw[4], cw[3], cw[1], cw[5], cw[4], cw[5], cw[2];
    }
    const auto s = principal_stresses<scalar_type, Dim>(sw, zw);
    return inner_.evaluate(s[0], s[1], s[2]);
  }

 private:
  Inner inner_{};
  scalar_type depth_ = scalar_type(0.5);
};

}  // namespace iksph
