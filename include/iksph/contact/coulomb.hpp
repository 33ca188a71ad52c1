// Coulomb contact for failed particles, and weak planes (natural fractures) in intact ones.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "iksph/base/principal.hpp"
#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"
#include "iksph/contact/concept.hpp"

namespace iksph {

/// Coulomb contact (`Config::contact`): a failed particle keeps its mass, moves, and carries a
/// crack plane of normal n with no tension and cohesionless Coulomb friction on it. Its law acts
/// on the effective stress sigma' = sigma + p_f I (p_f: the water pressure of a water particle,
/// 0 for a dry one), by an elastic trial (the stepper's stress update) and this return map:
/// 1. no tension: every principal effective stress is cut at 0 (an open crack carries -p_f I,
///    the water load; a dry open crack nothing);
/// 2. friction on the plane: the shear traction |tau| = |sigma' n - sigma'_n n| is limited to
///    mu max(0, -sigma'_n), keeping sigma'_n and the stress parallel to the plane.
/// A closed crack so carries its contact pressure and at most its friction; a closed crack whose
/// stress is compressive and within friction is untouched (bit for bit).
///
/// Open and closed: a crack whose trial effective normal stress turns tensile (sigma'_n > 0)
/// opens. An open failed particle is today's: stress free and frozen, a ghost of the
/// failed-neighbour rule, which loads its faces with the water pressure (use the moving-ghost
/// rule with shielding, extrapolated_pair_rule<S, true>, as presets::hydrofrac does: a
/// one-particle-wide crack then opens as Sneddon's, where a contact band in the continuum
/// opens 1.6 times too wide). It closes again when its faces come back: its two face partners
/// (the nearest moving particles on either side along n when it opened) are back to their
/// separation along n at opening; it then moves with its neighbours' mean velocity and carries
/// the contact law from zero stress.
///
/// The plane of a particle that fails in the run (on_failure): in tension, normal to the largest
/// principal stress; in shear, the Mohr-Coulomb plane, its normal turned from that direction by
/// 45 deg - phi_r / 2 towards the most compressive one (of the two conjugate planes, the one
/// turned counter-clockwise in 2D). Friction mu = tan(phi_r), phi_r the residual friction angle.
/// Set-up cracks (slits, natural fractures failed at step 0) must be given their plane:
/// set_crack_plane(n_real, i, n), and the water of a well set_cavity(n_real, i); the stepper
/// refuses a failed particle without either.
///
/// A weak plane (set_weak_plane: a natural fracture in intact rock) of cohesion c, friction mu
/// and tensile strength T fails when, at effective stress sigma' = sigma + p I (p: the water
/// pressure of an adjacent water particle, 0 when none), sigma'_n > T (opening) or
/// |tau| > c + mu max(0, -sigma'_n) (slip). It then becomes a crack plane with its own normal and
/// friction mu (c = T = 0). Until then the particle is intact rock (elastic, and judged by the
/// rock's fracture criterion too).
template <int Dim = 2, std::floating_point Scalar = double>
struct coulomb_contact {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  static constexpr bool enabled = true;
  using vector_type = vector_t<Scalar, Dim>;
  using tensor_type = tensor_t<Scalar, Dim>;

  /// What a particle carries.
  enum class plane_kind : std::uint8_t {
    none = 0,    ///< intact rock: no plane
    weak = 1,    ///< intact, with a weak plane (c, mu, T)
    crack = 2,   ///< failed: a cohesionless crack plane with friction mu
    cavity = 3,  ///< failed, set-up: an open cavity (a well's water): no effective stress at all
  };

  /// `residual_friction_angle`: phi_r of a crack that forms in the rock, deg, in [0, 89].
  explicit coulomb_contact(Scalar residual_friction_angle = 30) : phi_r_(residual_friction_angle) {
    validate();
  }

  void validate() const {
    if (!(phi_r_ >= 0 && phi_r_ <= 89))
      throw std::invalid_argument(
          "coulomb_contact: 'residual_friction_angle' must lie in [0, 89] deg (got " +
          std::to_string(phi_r_) + ")");
  }

  /// Crack tips grow at the rock's toughness (core/tip_pass.hpp): the intact particle ahead of
  /// an open crack's end fails in tension when the stress intensity read from the openings
  /// behind the end (LEFM's w = (8 K / E') sqrt(r / (2 pi)), fitted 1.5-3.5 dx behind the tip)
  /// reaches `k_ic` (Pa m^0.5, > 0); `plane_modulus` is E' = E / (1 - nu^2) in 2D (Pa, > 0).
  /// Off by default (k_ic = 0): the fracture criterion alone decides, as before.
  void set_tip_toughness(Scalar k_ic, Scalar plane_modulus) {
    if (!(k_ic > 0 && std::isfinite(k_ic)))
      throw std::invalid_argument(
          "coulomb_contact::set_tip_toughness: 'tip_toughness' must be finite and > 0 Pa m^0.5 "
          "(got " +
          std::to_string(k_ic) + ")");
    if (!(plane_modulus > 0 && std::isfinite(plane_modulus)))
      throw std::invalid_argument(
          "coulomb_contact::set_tip_toughness: 'plane_modulus' must be finite and > 0 Pa (got " +
          std::to_string(plane_modulus) + ")");
    k_ic_ = k_ic, e_prime_ = plane_modulus;
  }
  /// K_Ic of the tips, Pa m^0.5 (0: off), and E', Pa.
  [[nodiscard]] Scalar tip_toughness() const noexcept { return k_ic_; }
  [[nodiscard]] Scalar plane_modulus() const noexcept { return e_prime_; }

  [[nodiscard]] Scalar residual_friction_angle() const noexcept { return phi_r_; }
  [[nodiscard]] Scalar residual_friction() const noexcept {
    return std::tan(phi_r_ * Scalar(3.14159265358979323846) / 180);
  }

  /// Sizes the per-particle planes for n real particles. Planes set before (set_crack_plane,
  /// set_weak_plane) are kept; throws if they were set for a different particle count.
  void setup(std::size_t n) {
    if (kind_.empty()) {
      resize(n);
    } else if (kind_.size() != n) {
      throw std::invalid_argument(
          "coulomb_contact: planes were set for " + std::to_string(kind_.size()) +
          " particles, the particle set has " + std::to_string(n) + " real particles");
    }
  }

  /// Particle i (failed at set-up: a slit, a natural fracture) is a crack of unit normal n, with
  /// friction mu (default: the residual friction). Call before building the stepper, for each
  /// set-up failed particle; `n_real` is the particle set's real count.
  void set_crack_plane(std::size_t n_real, std::size_t i, const vector_type& n, Scalar mu = -1) {
    at(n_real, i);
    check_normal(n, "set_crack_plane");
    if (mu < 0) mu = residual_friction();
    check_range(mu, "friction", "set_crack_plane");
    kind_[i] = static_cast<std::uint8_t>(plane_kind::crack);
    normal_[i] = n.normalized();
    mu_[i] = mu, c_[i] = 0, t_[i] = 0;
  }

  /// Particle i (failed at set-up) fills an open cavity, e.g. the water inside a well: it carries
  /// no effective stress (sigma = -p_f I) whatever it is squeezed by.
  void set_cavity(std::size_t n_real, std::size_t i) {
    at(n_real, i);
    kind_[i] = static_cast<std::uint8_t>(plane_kind::cavity);
    normal_[i].setZero();
    mu_[i] = 0, c_[i] = 0, t_[i] = 0;
  }

  /// Intact particle i carries a weak plane of unit normal n, cohesion c (Pa, >= 0), friction
  /// coefficient mu (>= 0) and tensile strength t (Pa, >= 0).
  void set_weak_plane(std::size_t n_real, std::size_t i, const vector_type& n, Scalar cohesion,
                      Scalar mu, Scalar tensile) {
    at(n_real, i);
    check_normal(n, "set_weak_plane");
    check_range(cohesion, "cohesion", "set_weak_plane");
    check_range(mu, "friction", "set_weak_plane");
    check_range(tensile, "tensile_strength", "set_weak_plane");
    kind_[i] = static_cast<std::uint8_t>(plane_kind::weak);
    normal_[i] = n.normalized();
    mu_[i] = mu, c_[i] = cohesion, t_[i] = tensile;
  }

  [[nodiscard]] plane_kind kind(std::size_t i) const { return static_cast<plane_kind>(kind_[i]); }
  [[nodiscard]] bool has_plane(std::size_t i) const {
    return i < kind_.size() && kind_[i] != static_cast<std::uint8_t>(plane_kind::none);
  }
  [[nodiscard]] bool has_weak_plane(std::size_t i) const {
    return i < kind_.size() && kind_[i] == static_cast<std::uint8_t>(plane_kind::weak);
  }
  [[nodiscard]] const vector_type& normal(std::size_t i) const { return normal_[i]; }
  [[nodiscard]] Scalar friction(std::size_t i) const { return mu_[i]; }

  /// Particle i failed at total stress s (in-plane; zz unused here) in mode m: a weak plane
  /// becomes a crack of its own normal and friction; rock gets the plane of the class comment.
  template <class T>
  void on_failure(std::size_t i, const T& s, Scalar, failure_mode m) {
    if (kind_[i] == static_cast<std::uint8_t>(plane_kind::weak)) {
      kind_[i] = static_cast<std::uint8_t>(plane_kind::crack);
      c_[i] = 0, t_[i] = 0;
      return;
    }
    Eigen::SelfAdjointEigenSolver<tensor_type> es(s);  // eigenvalues ascending
    const vector_type e1 = es.eigenvectors().col(Dim - 1), e3 = es.eigenvectors().col(0);
    vector_type n = e1;
    if (m == failure_mode::shear) {
      const Scalar th = (Scalar(45) - phi_r_ / 2) * Scalar(3.14159265358979323846) / 180;
      n = std::cos(th) * e1 + std::sin(th) * e3;
    }
    kind_[i] = static_cast<std::uint8_t>(plane_kind::crack);
    normal_[i] = n.normalized();
    mu_[i] = residual_friction(), c_[i] = 0, t_[i] = 0;
  }

  /// Whether the weak plane of intact particle i fails at total stress s with pore pressure p on
  /// it: tensile (opening) when sigma'_n > T, shear (slip) when |tau| > c + mu max(0, -sigma'_n).
  template <class T>
  [[nodiscard]] failure_mode plane_check(std::size_t i, const T& s, Scalar, Scalar p) const {
    if (kind_[i] != static_cast<std::uint8_t>(plane_kind::weak)) return failure_mode::none;
    const vector_type& n = normal_[i];
    const vector_type t = s * n + p * n;
    const Scalar sn = n.dot(t);
    if (sn > t_[i]) return failure_mode::tensile;
    // Shear traction below 1e-9 of the stress is round-off (a principal plane of a cohesionless
    // fracture at sigma'_n -> 0 would otherwise be called slipping just before it opens).
    const Scalar tau = (t - sn * n).norm(), noise = Scalar(1e-9) * s.norm();
    if (tau > c_[i] + mu_[i] * std::max(Scalar(0), -sn) + noise) return failure_mode::shear;
    return failure_mode::none;
  }

  /// The return map of failed particle i (class comment), on its total stress (s, zz) with pore
  /// pressure p; zz is sigma_zz in 2D (a principal stress of plane strain), unused in 3D.
  template <class T>
  bool return_map(std::size_t i, T& s, Scalar& zz, Scalar p) const {
    bool changed = false;
    if (kind_[i] == static_cast<std::uint8_t>(plane_kind::cavity)) {  // no effective stress
      changed = s != -p * tensor_type::Identity() || (Dim == 2 && zz != -p);
      s = -p * tensor_type::Identity();
      if constexpr (Dim == 2) zz = -p;
      return changed;
    }
    tensor_type se = s + p * tensor_type::Identity();
    if constexpr (Dim == 2) {
      if (zz + p > 0) zz = -p, changed = true;
    }
    // 1. No tension. Largest eigenvalue first: only a tensile state is decomposed.
    if (max_eigenvalue<Scalar, Dim>(se) > 0) {
      Eigen::SelfAdjointEigenSolver<tensor_type> es(se);
      const auto lam = es.eigenvalues().cwiseMin(Scalar(0));
      se = es.eigenvectors() * lam.asDiagonal() * es.eigenvectors().transpose();
      changed = true;
    }
    // 2. Friction on the plane.
    if (kind_[i] == static_cast<std::uint8_t>(plane_kind::crack)) {
      const vector_type& n = normal_[i];
      const vector_type t = se * n;
      const Scalar sn = n.dot(t);
      const vector_type tv = t - sn * n;
      const Scalar tau = tv.norm(), lim = c_[i] + mu_[i] * std::max(Scalar(0), -sn);
      if (tau > lim) {
        const tensor_type d = tv * n.transpose() + n * tv.transpose();
        se += (lim / tau - 1) * d;
        changed = true;
      }
    }
    if (changed) s = se - p * tensor_type::Identity();
    return changed;
  }

  /// A closed crack opens when its trial effective normal stress is tensile, sigma'_n > 0; a
  /// cavity is always open.
  template <class T>
  [[nodiscard]] bool opens(std::size_t i, const T& s, Scalar, Scalar p) const {
    if (kind_[i] == static_cast<std::uint8_t>(plane_kind::cavity)) return true;
    if (kind_[i] != static_cast<std::uint8_t>(plane_kind::crack)) return false;
    const vector_type& n = normal_[i];
    return n.dot(s * n) + p > 0;
  }
  [[nodiscard]] bool is_open(std::size_t i) const { return open_[i] != 0; }
  /// Particle i fills a set-up cavity (set_cavity): a well's water.
  [[nodiscard]] bool is_cavity(std::size_t i) const {
    return kind_[i] == static_cast<std::uint8_t>(plane_kind::cavity);
  }
  /// Records that failed particle i opened or closed.
  void set_open(std::size_t i, bool open) { open_[i] = open ? 1 : 0; }
  /// An open crack may close again (the stepper closes it when its faces come back); a cavity
  /// never does.
  [[nodiscard]] bool can_close(std::size_t i) const {
    return kind_[i] == static_cast<std::uint8_t>(plane_kind::crack);
  }

  /// Per-particle planes for checkpoints (base/hooks.hpp).
  template <class V>
  void fields(V& v) {
    visit(*this, v);
  }
  template <class V>
  void fields(V& v) const {
    visit(*this, v);
  }

 private:
  template <class Self, class V>
  static void visit(Self& s, V& v) {
    v("contact_kind", s.kind_, true), v("contact_normal", s.normal_, true);
    v("contact_friction", s.mu_, true), v("contact_cohesion", s.c_, true);
    v("contact_tensile", s.t_, true), v("contact_open", s.open_, true);
  }

  void resize(std::size_t n) {
    kind_.assign(n, 0);
    normal_.assign(n, vector_type::Zero());
    mu_.assign(n, 0), c_.assign(n, 0), t_.assign(n, 0);
    open_.assign(n, 0);
  }
  void at(std::size_t n_real, std::size_t i) {
    if (kind_.empty()) resize(n_real);
    if (kind_.size() != n_real)
      throw std::invalid_argument("coulomb_contact: planes were set for " +
                                  std::to_string(kind_.size()) + " particles, not " +
                                  std::to_string(n_real));
    if (i >= n_real)
      throw std::invalid_argument("coulomb_contact: particle " + std::to_string(i) +
                                  " is not a real particle (n_real = " + std::to_string(n_real) +
                                  ")");
  }
  static void check_normal(const vector_type& n, const char* fn) {
    if (!(n.allFinite() && n.norm() > Scalar(1e-12)))
      throw std::invalid_argument(std::string("coulomb_contact::") + fn +
                                  ": the normal must be finite and non-zero");
  }
  static void check_range(Scalar x, const char* field, const char* fn) {
    if (!(x >= 0 && std::isfinite(x)))
      throw std::invalid_argument(std::string("coulomb_contact::") + fn + ": '" + field +
                                  "' must be finite and >= 0 (got " + std::to_string(x) + ")");
  }
  Scalar phi_r_;
  Scalar k_ic_ = 0, e_prime_ = 0;
  std::vector<std::uint8_t> kind_, open_;
  std::vector<vector_type> normal_;
  std::vector<Scalar> mu_, c_, t_;
};

static_assert(ContactModel<coulomb_contact<2, double>>);
static_assert(ContactModel<coulomb_contact<3, double>>);

}  // namespace iksph
