// Regularised fracture initiation: any criterion evaluated on the stress averaged over a material
// length l_c (non-local averaging), so that initiation at a sharp tip does not depend on dx.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "iksph/base/hooks.hpp"
#include "iksph/base/openmp.hpp"
#include "iksph/base/principal.hpp"
#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"
#include "iksph/fracture/concept.hpp"
#include "iksph/fracture/mohr_coulomb.hpp"

namespace iksph {

/// Whether regularised<Inner> may skip the averaging around particles that do not fail locally.
enum class regularised_filter : std::uint8_t {
  convex,  ///< average only within l_c of a locally failing particle (Inner convex: see below)
  off,     ///< average around every intact particle (any Inner; costly)
};

/// The fracture criterion `Inner` (e.g. mohr_coulomb, rankine, or a user's) evaluated on the
/// stress averaged over a material length: a FieldCriterion (fracture/concept.hpp).
///
/// **What it computes.** For an intact real particle i, the non-local stress (Pijaudier-Cabot
/// and Bazant 1987; Bazant and Jirasek 2002)
///   sigma_bar_i = sum_j w(|x_j - x_i|) V_j sigma_j / sum_j w(|x_j - x_i|) V_j,
///   w(r) = (1 - r^2 / l_c^2)^2 for r < l_c, else 0  (the "bell" weight, w(0) = 1),
/// over the INTACT REAL particles j (i itself included), V_j = m_j / rho_j; in 2D plane strain
/// sigma_zz = tau_zz - p is averaged the same way. Its principal stresses
/// (base/principal.hpp) go to `inner.evaluate(s1, s2, s3)`, which also gives the failure mode
/// (tensile or shear) of the averaged stress.
///
/// **What l_c is.** A material length, not a numerical one: the radius over which the rock
/// "feels" the stress before a crack can start, Bazant's characteristic length, of order
/// (K_Ic / sigma_t)^2 (Irwin's process-zone size is (K_Ic / sigma_t)^2 / (2 pi) in plane
/// strain). With it, a sharp tip fails when the stress averaged over l_c reaches the strength
/// (a finite load as dx -> 0), where the local criterion fails when the stress of the first
/// particle row does (it grows like K / sqrt(dx): the initiation load falls by about sqrt(2)
/// per halving of dx). It must span a few particles to be resolved: for l_c < 2 dx the average
/// holds few neighbours and initiation depends on dx again (`iksph check` warns); measured
/// (docs/validation.md, "Regularised initiation"), the figure settles from about 5 dx on. l_c may
/// exceed the kernel support: the wrapper bins the particles in its own cells of size l_c.
///
/// **Free surfaces, cracks, wells.** The average runs over the material only: damaged and
/// water particles and boundary (layer) particles carry no weight, and the weights are
/// normalised over what is left, so near a free surface or a crack face sigma_bar is a one-sided
/// mean of the solid's stress (the material's own stress is not diluted by the void).
///
/// **l_c = 0** is the local criterion: `evaluate_particle` returns exactly the verdict the
/// stepper gives `Inner` on the particle's own principal stresses (bit for bit), and `prepare`
/// does nothing.
///
/// **The pre-filter (`regularised_filter::convex`, the default).** If the SAFE set of `Inner`
/// (the stresses it does not fail) is convex in stress space, an average of safe stresses is
/// safe (sigma_bar is a convex combination: the weights are >= 0 and sum to one). So sigma_bar_i
/// can fail only if some intact particle within l_c of i fails locally. `prepare` evaluates the
/// local verdicts (as cheap as the local criterion); when none fails (most steps) nothing is
/// averaged, else only the particles within l_c of a locally failing one are. Rankine
/// (s1 >= sigma_t: s1 is a convex function of the tensor) and Mohr-Coulomb with its tension
/// cut-off (s1 (1 + sin phi) / 2 - s3 (1 - sin phi) / 2 >= c cos phi, s1 convex and s3 concave)
/// are convex; so are Drucker-Prager and Tresca. A NON-convex criterion (e.g. Hoek-Brown's
/// curved envelope with a cap, or one with a hole in its safe set) must use
/// `regularised_filter::off`, which averages around every intact particle at every check.
/// Rounding: the filter can only differ from `off` where sigma_bar lies within a few ulps of the
/// envelope.
///
/// Cost with the filter: one principal-stress evaluation per intact particle per check; when a
/// particle fails locally, an O(N) binning and ~pi (l_c / dx)^2 neighbours for each candidate.
template <class Inner>
  requires FractureCriterion<Inner>
struct regularised {
  using scalar_type = typename Inner::scalar_type;
  using inner_type = Inner;
  static constexpr bool enabled = Inner::enabled;

  /// l_c = 0: the inner criterion, local.
  regularised() = default;
  /// `inner` evaluated on the stress averaged over `length` = l_c (m, finite and >= 0; 0 =
  /// local). Throws std::invalid_argument naming the field and its range.
  explicit regularised(Inner inner, scalar_type length = 0,
                       regularised_filter filter = regularised_filter::convex)
      : inner_(std::move(inner)), lc_(length), filter_(filter) {
    validate();
  }

  /// Throws std::invalid_argument for a bad l_c (negative, NaN or infinite), then validates the
  /// inner criterion if it can be.
  void validate() const {
    if (!(lc_ >= 0) || !std::isfinite(lc_))
      throw std::invalid_argument(
          "regularised: 'length' (l_c) must be finite and >= 0 m (0 = local), got " +
          std::to_string(static_cast<double>(lc_)));
    validate_policy(inner_);
  }

  [[nodiscard]] const Inner& inner() const noexcept { return inner_; }
  [[nodiscard]] scalar_type length() const noexcept { return lc_; }
  [[nodiscard]] regularised_filter filter() const noexcept { return filter_; }

  /// The inner criterion on the given principal stresses (a plain FractureCriterion call).
  [[nodiscard]] failure_mode evaluate(scalar_type s1, scalar_type s2, scalar_type s3) const {
    return inner_.evaluate(s1, s2, s3);
  }

  /// Once per failure check: the local verdicts (with the filter), the candidates and the cells.
  template <int Dim>
  void prepare(const criterion_view<Dim, scalar_type>& v) {
    if (lc_ == 0) return;
    const auto& ps = v.ps;
    const std::size_t nr = ps.n_real;
    candidate_.assign(nr, 0);
    any_ = false;
    if (filter_ == regularised_filter::convex) {
      local_.assign(nr, 0);
      const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(nr);
      IKSPH_OMP_PARALLEL_FOR
      for (std::ptrdiff_t k = 0; k < n; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        if (!intact(ps, i)) continue;
        local_[i] = static_cast<std::uint8_t>(local_verdict(ps, i) != failure_mode::none);
      }
      for (std::size_t i = 0; i < nr && !any_; ++i) any_ = local_[i] != 0;
      if (!any_) return;  // nothing can fail: no cells needed
    }
    bin(ps);
    if (filter_ == regularised_filter::off) {
      for (std::size_t i = 0; i < nr; ++i) candidate_[i] = intact(ps, i);
      any_ = true;
      return;
    }
    const scalar_type lc2 = lc_ * lc_;
    for (std::size_t i = 0; i < nr; ++i) {
      if (!local_[i]) continue;
      for_each_near(ps, i, [&](std::size_t j, scalar_type r2) {
        if (r2 < lc2) candidate_[j] = 1;
      });
    }
  }

  /// The verdict for the intact real particle i (const, thread safe after prepare).
  template <int Dim>
  [[nodiscard]] failure_mode evaluate_particle(const criterion_view<Dim, scalar_type>& v,
                                               std::size_t i) const {
    const auto& ps = v.ps;
    if (lc_ == 0) return local_verdict(ps, i);
    if (!any_ || i >= candidate_.size() || !candidate_[i]) return failure_mode::none;
    const auto s = averaged_principal(ps, i);
    return inner_.evaluate(s[0], s[1], s[2]);
  }

  /// The principal stresses s1 >= s2 >= s3 of the stress averaged around the real particle i
  /// over the intact real particles within l_c (the particle's own for l_c = 0). Needs the cells
  /// of a `prepare` on the same particles with the filter off, or with i a candidate.
  template <class Particles>
  [[nodiscard]] std::array<scalar_type, 3> averaged_principal(const Particles& ps,
                                                              std::size_t i) const {
    constexpr int dim = Particles::dimension;
    using tensor = tensor_t<scalar_type, dim>;
    if (lc_ == 0) return principal_stresses<scalar_type, dim>(ps.stress(i), own_zz(ps, i));
    const scalar_type inv_lc2 = 1 / (lc_ * lc_);
    tensor sum = tensor::Zero();
    scalar_type sum_zz = 0, wsum = 0;
    for_each_near(ps, i, [&](std::size_t j, scalar_type r2) {
      const scalar_type q = 1 - r2 * inv_lc2;
      if (q <= 0) return;
      const scalar_type w = q * q * ps.mass[j] / ps.rho[j];
      sum += w * ps.stress(j);
      if constexpr (dim == 2) sum_zz += w * (ps.tau_zz[j] - ps.p[j]);
      wsum += w;
    });
    // i itself is intact and at r = 0: wsum > 0.
    return principal_stresses<scalar_type, dim>(tensor(sum / wsum), sum_zz / wsum);
  }

 private:
  template <class Particles>
  static bool intact(const Particles& ps, std::size_t i) {
    return ps.state[i] == static_cast<std::uint8_t>(particle_state::intact);
  }
  template <class Particles>
  static scalar_type own_zz(const Particles& ps, std::size_t i) {
    if constexpr (Particles::dimension == 2)
      return ps.tau_zz[i] - ps.p[i];
    else
      return scalar_type(0);
  }
  /// Exactly the stepper's local evaluation (core/tracker.hpp check_failures).
  template <class Particles>
  failure_mode local_verdict(const Particles& ps, std::size_t i) const {
    const auto s =
        principal_stresses<scalar_type, Particles::dimension>(ps.stress(i), own_zz(ps, i));
    return inner_.evaluate(s[0], s[1], s[2]);
  }

  /// Bins the intact real particles into cells of edge >= l_c (doubled until there are at most
  /// 4 N + 16 cells).
  template <class Particles>
  void bin(const Particles& ps) {
    constexpr int dim = Particles::dimension;
    const std::size_t nr = ps.n_real;
    lo_.fill(0);
    std::array<double, 3> hi{0, 0, 0};
    bool first = true;
    for (std::size_t i = 0; i < nr; ++i) {
      for (int d = 0; d < dim; ++d) {
        const double x = static_cast<double>(ps.x[i][d]);
        lo_[d] = first ? x : std::min(lo_[d], x);
        hi[d] = first ? x : std::max(hi[d], x);
      }
      first = false;
    }
    cell_ = static_cast<double>(lc_) * (1 + 1e-9);
    const double cap = 4.0 * static_cast<double>(nr) + 16.0;
    for (;;) {
      double total = 1;
      for (int d = 0; d < dim; ++d) {
        dims_[d] = static_cast<std::int64_t>(std::floor((hi[d] - lo_[d]) / cell_)) + 1;
        total *= static_cast<double>(dims_[d]);
      }
      if (total <= cap) break;
      cell_ *= 2;
    }
    for (int d = dim; d < 3; ++d) dims_[d] = 1;
    const std::size_t cells = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
    start_.assign(cells + 1, 0);
    cell_of_.assign(nr, -1);
    for (std::size_t i = 0; i < nr; ++i) {
      if (!intact(ps, i)) continue;
      cell_of_[i] = static_cast<std::int64_t>(linear(cell_coords(ps.x[i])));
      ++start_[static_cast<std::size_t>(cell_of_[i]) + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    order_.resize(start_[cells]);
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < nr; ++i)
      if (cell_of_[i] >= 0) order_[fill[static_cast<std::size_t>(cell_of_[i])]++] = i;
  }

  template <class Vector>
  std::array<std::int64_t, 3> cell_coords(const Vector& x) const {
    std::array<std::int64_t, 3> c{0, 0, 0};
    for (int d = 0; d < static_cast<int>(x.size()); ++d) {
      const auto k =
          static_cast<std::int64_t>(std::floor((static_cast<double>(x[d]) - lo_[d]) / cell_));
      c[d] = std::clamp<std::int64_t>(k, 0, dims_[d] - 1);
    }
    return c;
  }
  [[nodiscard]] std::size_t linear(const std::array<std::int64_t, 3>& c) const {
    return static_cast<std::size_t>(c[0] + dims_[0] * (c[1] + dims_[1] * c[2]));
  }

  /// Calls f(j, r^2) for every binned (intact real) particle j in the cells around particle i.
  template <class Particles, class F>
  void for_each_near(const Particles& ps, std::size_t i, F&& f) const {
    constexpr int dim = Particles::dimension;
    const auto c = cell_coords(ps.x[i]);
    std::array<std::int64_t, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int d = 0; d < dim; ++d) {
      lo[d] = std::max<std::int64_t>(c[d] - 1, 0);
      hi[d] = std::min<std::int64_t>(c[d] + 1, dims_[d] - 1);
    }
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
          const std::size_t cell = linear({x, y, z});
          for (std::size_t p = start_[cell]; p < start_[cell + 1]; ++p) {
            const std::size_t j = order_[p];
            f(j, (ps.x[j] - ps.x[i]).squaredNorm());
          }
        }
  }

  Inner inner_{};
  scalar_type lc_ = 0;
  regularised_filter filter_ = regularised_filter::convex;
  // Caches of the last prepare (rebuilt at each; no run-time state to checkpoint).
  bool any_ = false;
  std::vector<std::uint8_t> local_, candidate_;
  std::vector<std::int64_t> cell_of_;
  std::vector<std::size_t> start_, order_;
  std::array<double, 3> lo_{0, 0, 0};
  std::array<std::int64_t, 3> dims_{1, 1, 1};
  double cell_ = 0;
};

static_assert(FieldCriterion<regularised<rankine<double>>, 2>);
static_assert(FieldCriterion<regularised<rankine<double>>, 3>);
static_assert(FieldCriterion<regularised<mohr_coulomb<double>>, 2>);

}  // namespace iksph
