// Fracture bookkeeping of a stepper: failure checks, water discrimination, shielding weights, event
// log.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "iksph/base/neighbour_list.hpp"
#include "iksph/base/openmp.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/base/principal.hpp"
#include "iksph/base/state.hpp"
#include "iksph/fracture/concept.hpp"
#include "iksph/loading/discrimination.hpp"

namespace iksph::detail {

template <class Scalar, int Dim>
class fracture_tracker {
 public:
  using particles_type = particle_set<Dim, Scalar>;
  using event_type = fracture_event<Scalar, Dim>;

  [[nodiscard]] const std::vector<event_type>& events() const noexcept { return events_; }
  [[nodiscard]] const std::vector<std::uint8_t>& pair_weights() const noexcept { return w_; }
  /// Per pair (aligned with nl.indices), the water particle that cuts a pair of weight 2: its
  /// pressure is the load across the pair (recorded only when compute_shielding was asked to).
  [[nodiscard]] const std::vector<index_type>& pair_cutters() const noexcept { return cut_by_; }

  static bool intact(const particles_type& ps, std::size_t i) {
    return ps.state[i] == static_cast<std::uint8_t>(particle_state::intact);
  }

  /// With a contact model failed particles keep their stress and velocity (contact/concept.hpp).
  void keep_failed(bool keep) noexcept { keep_ = keep; }
  /// The particles that failed in the last check (in index order), and the mode each failed in.
  [[nodiscard]] const std::vector<index_type>& fresh() const noexcept { return fresh_; }
  [[nodiscard]] failure_mode mode(std::size_t i) const {
    return static_cast<failure_mode>(mode_[i]);
  }

  /// Sets failed particles stress free and at rest (they are frozen: xi = 0).
  static void clear_failed(particles_type& ps, std::size_t i) {
    ps.p[i] = 0;
    ps.tau[i].setZero();
    if constexpr (Dim == 2) ps.tau_zz[i] = 0;
    ps.v[i].setZero();
  }

  /// Applies `criterion` to every intact real particle (flags in parallel,
  /// events in index order so the log is deterministic), then lets `disc` turn damaged particles
  /// into water. Returns true when any state changed. A FieldCriterion (fracture/concept.hpp)
  /// is prepared once and then asked per particle; any other criterion reads the particle's own
  /// principal stresses. `support` and `spacing` (m) are passed to a field criterion's view.
  template <class Criterion, class Disc>
  bool check_failures(particles_type& ps, const neighbour_list& nl, Criterion& criterion,
                      Disc& disc, Scalar flood_radius, std::size_t step, Scalar time,
                      Scalar pressure, Scalar support = 0, Scalar spacing = 0) {
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(ps.n_real);
    mode_.assign(ps.n_real, static_cast<std::uint8_t>(failure_mode::none));
    if constexpr (FieldCriterion<Criterion, Dim>) {
      const criterion_view<Dim, Scalar> view{ps, nl, support, spacing};
      criterion.prepare(view);
      const Criterion& cc = criterion;
      IKSPH_OMP_PARALLEL_FOR
      for (std::ptrdiff_t k = 0; k < nr; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        if (!intact(ps, i)) continue;
        mode_[i] = static_cast<std::uint8_t>(cc.evaluate_particle(view, i));
      }
    } else {
      IKSPH_OMP_PARALLEL_FOR
      for (std::ptrdiff_t k = 0; k < nr; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        if (!intact(ps, i)) continue;
        Scalar zz = 0;
        if constexpr (Dim == 2) zz = ps.tau_zz[i] - ps.p[i];
        const auto s = principal_stresses<Scalar, Dim>(ps.stress(i), zz);
        mode_[i] = static_cast<std::uint8_t>(criterion.evaluate(s[0], s[1], s[2]));
      }
    }
    return commit(ps, nl, disc, flood_radius, step, time, pressure);
  }

  /// The weak planes of a contact model (contact/concept.hpp): every intact real particle that
  /// carries one is judged by `contact.plane_check` at its stress with the pore pressure of its
  /// wettest water neighbour within `flood_radius` (`pore(j)`: the pressure of water particle j,
  /// Pa; 0 without a water neighbour). Failures and flooding as check_failures.
  template <class Contact, class Disc, class Pore>
  bool check_planes(particles_type& ps, const neighbour_list& nl, const Contact& contact,
                    Disc& disc, Scalar flood_radius, std::size_t step, Scalar time, Scalar pressure,
                    const Pore& pore) {
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(ps.n_real);
    mode_.assign(ps.n_real, static_cast<std::uint8_t>(failure_mode::none));
    const Scalar r2 = flood_radius * flood_radius;
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t k = 0; k < nr; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      if (!intact(ps, i) || !contact.has_plane(i)) continue;
      Scalar p = 0;
      for (const index_type j : nl(static_cast<index_type>(i)))
        if (j < ps.n_real && ps.state[j] == static_cast<std::uint8_t>(particle_state::water) &&
            (ps.x[j] - ps.x[i]).squaredNorm() <= r2)
          p = std::max(p, Scalar(pore(j)));
      Scalar zz = 0;
      if constexpr (Dim == 2) zz = ps.tau_zz[i] - ps.p[i];
      mode_[i] = static_cast<std::uint8_t>(contact.plane_check(i, ps.stress(i), zz, p));
    }
    return commit(ps, nl, disc, flood_radius, step, time, pressure);
  }

  /// Fails the intact real particles that `mark(modes)` marks (modes[i]: a failure_mode, sized
  /// n_real, all none on entry): a rule that judges a neighbourhood rather than a particle (the
  /// crack-tip rule, core/tip_pass.hpp). Logging and flooding as check_failures.
  template <class Disc, class Mark>
  bool check_marked(particles_type& ps, const neighbour_list& nl, Disc& disc, Scalar flood_radius,
                    std::size_t step, Scalar time, Scalar pressure, Mark&& mark) {
    mode_.assign(ps.n_real, static_cast<std::uint8_t>(failure_mode::none));
    mark(mode_);
    for (std::size_t i = 0; i < ps.n_real; ++i)
      if (!intact(ps, i)) mode_[i] = static_cast<std::uint8_t>(failure_mode::none);
    return commit(ps, nl, disc, flood_radius, step, time, pressure);
  }

 private:
  /// Marks the particles with a mode in mode_ as damaged, logs them, floods.
  template <class Disc>
  bool commit(particles_type& ps, const neighbour_list& nl, Disc& disc, Scalar flood_radius,
              std::size_t step, Scalar time, Scalar pressure) {
    fresh_.clear();
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      if (mode_[i] == static_cast<std::uint8_t>(failure_mode::none)) continue;
      ps.state[i] = static_cast<std::uint8_t>(particle_state::damaged);
      if (!keep_) clear_failed(ps, i);
      const auto kind = mode_[i] == static_cast<std::uint8_t>(failure_mode::tensile)
                            ? event_kind::tensile_failure
                            : event_kind::shear_failure;
      events_.push_back({step, time, pressure, static_cast<index_type>(i), ps.x[i], kind});
      fresh_.push_back(static_cast<index_type>(i));
    }
    const bool flooded = flood(ps, nl, disc, flood_radius, fresh_, step, time, pressure);
    return !fresh_.empty() || flooded;
  }

 public:
  /// Water particle discrimination by the model `disc` (loading/discrimination.hpp), starting
  /// from the damaged particles `seeds` (every damaged particle when `all`); each particle it
  /// wets becomes water at once, stress free, with a `wetted` event. Returns true if any did.
  template <class Disc>
  bool flood(particles_type& ps, const neighbour_list& nl, Disc& disc, Scalar radius,
             const std::vector<index_type>& seeds, std::size_t step, Scalar time, Scalar pressure,
             bool all = false) {
    bool any = false;
    disc.flood(discrimination_view<Dim, Scalar>{ps, nl, radius, seeds, all}, [&](index_type i) {
      ps.state[i] = static_cast<std::uint8_t>(particle_state::water);
      if (!keep_) clear_failed(ps, i);
      events_.push_back({step, time, pressure, i, ps.x[i], event_kind::wetted});
      any = true;
    });
    return any;
  }

  /// Per-pair weights of three-point shielding, aligned with nl.indices: 1 for an intact pair; a
  /// pair of intact particles is cut where a failed particle lies within `radius` of the segment
  /// between them and projects strictly inside it: 2 if a water particle cuts it (a water-filled
  /// crack lies between them), else 0 (a dry one).
  /// `frozen(k)` says whether real particle k is a ghost (failed; with contact, failed and open).
  /// With `cutters`, each pair of weight 2 also records the water particle that cuts it
  /// (`pair_cutters`).
  template <class Frozen>
  void compute_shielding(const particles_type& ps, const neighbour_list& nl, Scalar radius,
                         const Frozen& frozen, bool cutters = false) {
    w_.assign(nl.indices.size(), 1);
    if (cutters) cut_by_.assign(nl.indices.size(), 0);
    const Scalar r2 = radius * radius;
    const std::ptrdiff_t nr = static_cast<std::ptrdiff_t>(ps.n_real);
    IKSPH_OMP_PARALLEL_FOR
    for (std::ptrdiff_t k = 0; k < nr; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      if (frozen(i)) continue;
      const auto row = nl(static_cast<index_type>(i));
      bool any_failed = false;
      for (const index_type m : row) any_failed = any_failed || (m < ps.n_real && frozen(m));
      if (!any_failed) continue;
      for (std::size_t a = 0; a < row.size(); ++a) {
        const index_type j = row[a];
        if (j < ps.n_real && frozen(j)) continue;
        const auto dij = ps.x[j] - ps.x[i];
        const Scalar len2 = dij.squaredNorm();
        Scalar nearest = std::numeric_limits<Scalar>::max();  // of a wet cutter to the midpoint
        for (const index_type m : row) {
          if (m >= ps.n_real || !frozen(m)) continue;
          const auto dim = ps.x[m] - ps.x[i];
          const Scalar t = dim.dot(dij);
          if (t <= 0 || t >= len2) continue;
          if ((dim - (t / len2) * dij).squaredNorm() < r2) {
            std::uint8_t& w = w_[nl.offsets[i] + a];
            if (ps.state[m] != static_cast<std::uint8_t>(particle_state::water)) {
              if (w != 2) w = 0;  // a dry cutter; a wet one decides
              continue;
            }
            w = 2;
            if (!cutters) break;
            // The cutter whose pressure loads the pair: the wet one nearest its midpoint.
            const Scalar d2 = (dim - Scalar(0.5) * dij).squaredNorm();
            if (d2 < nearest) nearest = d2, cut_by_[nl.offsets[i] + a] = m;
          }
        }
      }
    }
  }

  /// The run-time state (base/hooks.hpp): the shielding weights, their cutters and the event
  /// log, all of varying length.
  template <class V>
  void fields(V& v) {
    v("pair_weights", w_, true), v("pair_cutters", cut_by_, true), v("events", events_, true);
  }
  template <class V>
  void fields(V& v) const {
    v("pair_weights", w_, true), v("pair_cutters", cut_by_, true), v("events", events_, true);
  }

 private:
  std::vector<event_type> events_;
  std::vector<std::uint8_t> mode_, w_;
  std::vector<index_type> fresh_, cut_by_;
  bool keep_ = false;
};

}  // namespace iksph::detail
