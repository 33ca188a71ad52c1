// Run-time guards: stop a run with a clear message (step, particle, field, value) before NaN.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "iksph/base/particles.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/io/csv.hpp"

namespace iksph {

/// Limits of the run-time guard (`check`, `guarded_run`). The defaults are far outside
/// anything a valid small-strain solid run reaches, and close enough to catch a blow-up
/// many steps before the first NaN (docs/stability.md measures this on the CFL sweep).
template <class Scalar = double>
struct guard_limits {
  /// Allowed range of rho / rho0 of real particles, [min, max]: a volumetric strain of
  /// -50% .. +100%. 0 < min < 1 < max.
  Scalar min_density_ratio = Scalar(0.5);
  Scalar max_density_ratio = Scalar(2);
  /// Largest strain increment of one step, max_i |L_i|_F dt (Frobenius norm of the
  /// velocity gradient times the step). A stable explicit run of an elastic solid
  /// changes the strain by about |v| dt / dx << 1e-2 per step; > 0.
  Scalar max_strain_increment = Scalar(0.05);
  /// The time step may not fall below this fraction of `reference_dt` (a collapsing CFL
  /// step: accelerations or velocities running away). In (0, 1].
  Scalar min_dt_ratio = Scalar(1e-3);
  /// Reference time step, s; 0 = the first step of `guarded_run` (for `check` alone, 0 turns
  /// the dt floor off). >= 0.
  Scalar reference_dt = 0;
  /// `guarded_run` checks (and keeps a copy of the last good state) every this many steps;
  /// >= 1. A copy costs about one particle sweep: 10 keeps the overhead to a few percent.
  std::size_t check_every = 10;

  /// Throws std::invalid_argument naming the field and its allowed range.
  void validate() const {
    if (!(min_density_ratio > 0 && min_density_ratio < 1))
      throw std::invalid_argument("guard_limits: 'min_density_ratio' must lie in (0, 1), got " +
                                  std::to_string(min_density_ratio));
    if (!(max_density_ratio > 1) || !std::isfinite(max_density_ratio))
      throw std::invalid_argument("guard_limits: 'max_density_ratio' must be finite and > 1, got " +
                                  std::to_string(max_density_ratio));
    if (!(max_strain_increment > 0) || !std::isfinite(max_strain_increment))
      throw std::invalid_argument(
          "guard_limits: 'max_strain_increment' must be finite and > 0, got " +
          std::to_string(max_strain_increment));
    if (!(min_dt_ratio > 0 && min_dt_ratio <= 1))
      throw std::invalid_argument("guard_limits: 'min_dt_ratio' must lie in (0, 1], got " +
                                  std::to_string(min_dt_ratio));
    if (!(reference_dt >= 0) || !std::isfinite(reference_dt))
      throw std::invalid_argument("guard_limits: 'reference_dt' must be finite and >= 0 s, got " +
                                  std::to_string(reference_dt));
    if (check_every < 1) throw std::invalid_argument("guard_limits: 'check_every' must be >= 1");
  }
};

/// What a guard found: the first offending particle of the first failed check.
template <class Scalar = double>
struct guard_violation {
  std::size_t step = 0;      ///< stepper::step_count() at the check
  std::size_t particle = 0;  ///< particle index (for 'dt': the particle that sets the step)
  std::string field;         ///< e.g. "v[1]", "tau(0,1)", "rho/rho0", "|L| dt", "dt"
  Scalar value = 0;          ///< the offending value
  std::string limit;         ///< what it violates, e.g. "finite", "in [0.5, 2]"

  /// One line: "step S, particle I, field 'F' = V (must be LIMIT)".
  [[nodiscard]] std::string message() const {
    char shown[64];
    std::snprintf(shown, sizeof shown, "%.6g", static_cast<double>(value));
    return "step " + std::to_string(step) + ", particle " + std::to_string(particle) + ", field '" +
           field + "' = " + shown + " (must be " + limit + ")";
  }
};

/// Thrown by `guarded_run` when a check fails, after the last good state was written.
class guard_error : public std::runtime_error {
 public:
  guard_error(const std::string& what, std::size_t step, std::size_t particle, std::string field,
              double value, std::size_t last_good_step)
      : std::runtime_error(what),
        step_(step),
        particle_(particle),
        field_(std::move(field)),
        value_(value),
        last_good_step_(last_good_step) {}
  [[nodiscard]] std::size_t step() const noexcept { return step_; }
  [[nodiscard]] std::size_t particle() const noexcept { return particle_; }
  [[nodiscard]] const std::string& field() const noexcept { return field_; }
  [[nodiscard]] double value() const noexcept { return value_; }
  /// Step of the state handed to the writer.
  [[nodiscard]] std::size_t last_good_step() const noexcept { return last_good_step_; }

 private:
  std::size_t step_, particle_;
  std::string field_;
  double value_;
  std::size_t last_good_step_;
};

namespace detail {

template <class Scalar>
std::string guard_range(Scalar lo, Scalar hi) {
  char s[96];
  std::snprintf(s, sizeof s, "in [%.6g, %.6g]", static_cast<double>(lo), static_cast<double>(hi));
  return s;
}

template <class Scalar>
std::string guard_bound(const char* op, Scalar b, const char* name) {
  char s[128];
  std::snprintf(s, sizeof s, "%s %.6g, guard_limits::%s", op, static_cast<double>(b), name);
  return s;
}

/// First non-finite component of a matrix: sets `field` to name[r] or name(r,c).
template <class M>
bool first_non_finite(const M& m, const char* name, std::string& field, double& value) {
  for (int c = 0; c < m.cols(); ++c)
    for (int r = 0; r < m.rows(); ++r)
      if (!std::isfinite(m(r, c))) {
        field = m.cols() == 1
                    ? std::string(name) + "[" + std::to_string(r) + "]"
                    : std::string(name) + "(" + std::to_string(r) + "," + std::to_string(c) + ")";
        value = static_cast<double>(m(r, c));
        return true;
      }
  return false;
}

}  // namespace detail

/// Scans a stepper's state and returns the first violation, or nothing.
///
/// Order: non-finite values (x, v, rho, p, tau, tau_zz, e of every particle; the
/// acceleration `a` and velocity gradient `L` of real particles), then rho/rho0 of intact
/// real particles outside [min_density_ratio, max_density_ratio], then the strain
/// increment |L|_F dt above max_strain_increment (`dt`: the step that produced L, by
/// default the stepper's next one), then (if limits.reference_dt > 0) a next step
/// `next_dt() < min_dt_ratio * reference_dt`. Cost: a few sweeps over the particles.
template <class Config>
[[nodiscard]] std::optional<guard_violation<typename Config::scalar_type>> check(
    const stepper<Config>& s, const guard_limits<typename Config::scalar_type>& limits = {},
    std::optional<typename Config::scalar_type> dt_opt = std::nullopt) {
  using S = typename Config::scalar_type;
  constexpr int D = Config::dimension;
  const auto& ps = s.particles();
  const auto acc = s.accelerations();
  const auto grad = s.velocity_gradients();
  guard_violation<S> v;
  v.step = s.step_count();
  auto found = [&](std::size_t i, std::string field, double value, std::string limit) {
    v.particle = i;
    v.field = std::move(field);
    v.value = static_cast<S>(value);
    v.limit = std::move(limit);
    return std::optional<guard_violation<S>>(v);
  };
  std::string field;
  double value = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (detail::first_non_finite(ps.x[i], "x", field, value) ||
        detail::first_non_finite(ps.v[i], "v", field, value) ||
        detail::first_non_finite(ps.tau[i], "tau", field, value))
      return found(i, field, value, "finite");
    if (!std::isfinite(ps.rho[i])) return found(i, "rho", ps.rho[i], "finite");
    if (!std::isfinite(ps.p[i])) return found(i, "p", ps.p[i], "finite");
    if (!std::isfinite(ps.e[i])) return found(i, "e", ps.e[i], "finite");
    if constexpr (D == 2)
      if (!std::isfinite(ps.tau_zz[i])) return found(i, "tau_zz", ps.tau_zz[i], "finite");
    if (i < ps.n_real && (detail::first_non_finite(acc[i], "a", field, value) ||
                          detail::first_non_finite(grad[i], "L", field, value)))
      return found(i, field, value, "finite");
  }
  const S rho0 = s.policy().eos.reference_density();
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    if (ps.state[i] != 0) continue;  // failed particles are frozen
    const S ratio = ps.rho[i] / rho0;
    if (!(ratio >= limits.min_density_ratio && ratio <= limits.max_density_ratio))
      return found(i, "rho/rho0", ratio,
                   detail::guard_range(limits.min_density_ratio, limits.max_density_ratio) +
                       ", guard_limits::min/max_density_ratio");
  }
  const S dt = dt_opt ? *dt_opt : s.next_dt();
  std::size_t worst = 0;
  S worst_l = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const S l = grad[i].norm();
    if (l > worst_l) {
      worst_l = l;
      worst = i;
    }
  }
  if (worst_l * dt > limits.max_strain_increment)
    return found(worst, "|L| dt", worst_l * dt,
                 detail::guard_bound("<=", limits.max_strain_increment, "max_strain_increment"));
  const S next = s.next_dt();
  if (limits.reference_dt > 0 && !(next >= limits.min_dt_ratio * limits.reference_dt)) {
    // The particle that sets the CFL step: the largest |v| or |a|.
    std::size_t who = 0;
    S best = -1;
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const S m = ps.v[i].norm() / s.wave_speed() +
                  std::sqrt(acc[i].norm() * s.policy().kernel.h()) / s.wave_speed();
      if (m > best) {
        best = m;
        who = i;
      }
    }
    return found(who, "dt", next,
                 detail::guard_bound(">=", limits.min_dt_ratio * limits.reference_dt,
                                     "min_dt_ratio * reference_dt"));
  }
  return std::nullopt;
}

/// Writes a particle state as CSV (atomically, iksph/io/csv.hpp): one row per particle with
/// index, real (1) or boundary (0), state, x, v, rho, p, e, tau (row-major) and tau_zz (2D).
template <int Dim, class Scalar>
void write_state_csv(const std::filesystem::path& path, const particle_set<Dim, Scalar>& ps) {
  const char* axis[3] = {"x", "y", "z"};
  std::vector<std::string> cols{"index", "real", "state"};
  for (int d = 0; d < Dim; ++d) cols.push_back(axis[d]);
  for (int d = 0; d < Dim; ++d) cols.push_back(std::string("v") + axis[d]);
  cols.insert(cols.end(), {"rho", "p", "e"});
  for (int r = 0; r < Dim; ++r)
    for (int c = 0; c < Dim; ++c) cols.push_back(std::string("tau_") + axis[r] + axis[c]);
  if constexpr (Dim == 2) cols.push_back("tau_zz");
  io::csv_table t(cols);
  std::vector<double> row;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    row.assign({double(i), i < ps.n_real ? 1.0 : 0.0, double(ps.state[i])});
    for (int d = 0; d < Dim; ++d) row.push_back(double(ps.x[i][d]));
    for (int d = 0; d < Dim; ++d) row.push_back(double(ps.v[i][d]));
    row.insert(row.end(), {double(ps.rho[i]), double(ps.p[i]), double(ps.e[i])});
    for (int r = 0; r < Dim; ++r)
      for (int c = 0; c < Dim; ++c) row.push_back(double(ps.tau[i](r, c)));
    if constexpr (Dim == 2) row.push_back(double(ps.tau_zz[i]));
    t.add_row(row);
  }
  t.write(path);
}

/// The default last-good-state writer of `guarded_run`: `write_state_csv` to `path`.
/// Returns a description that ends up in the guard_error message.
struct csv_state_writer {
  std::filesystem::path path = "iksph_last_good_state.csv";

  template <int Dim, class Scalar>
  std::string operator()(const particle_set<Dim, Scalar>& ps, std::size_t step,
                         Scalar /*time*/) const {
    write_state_csv(path, ps);
    return "last good state (step " + std::to_string(step) + ") written to '" + path.string() + "'";
  }
};

/// Runs `n_steps` steps of `s` under the guard: checks the initial state and then every
/// `limits.check_every` steps and at the end, keeping a copy of the particle set of the
/// last check that passed. On a violation it calls
/// `writer(last_good_particles, last_good_step, last_good_time)` (its return value, if it
/// is a string, is appended to the message) and throws iksph::guard_error whose message
/// names the step, particle, field and value. Returns the number of steps taken.
/// `limits.reference_dt == 0` takes the first step's dt as the reference of the dt floor.
/// The stepper is left at the failing step (it cannot be rewound); the writer gets the
/// last good state. Throws std::invalid_argument for bad limits.
template <class Config, class Writer = csv_state_writer>
std::size_t guarded_run(stepper<Config>& s, std::size_t n_steps,
                        guard_limits<typename Config::scalar_type> limits = {},
                        Writer writer = Writer{}) {
  using S = typename Config::scalar_type;
  limits.validate();
  if (limits.reference_dt == 0) limits.reference_dt = s.next_dt();
  auto last = s.particles();
  std::size_t last_step = s.step_count();
  S last_time = s.time(), dt = s.next_dt();
  auto fail = [&](const guard_violation<S>& v) {
    std::string what = "iksph guard: " + v.message();
    using R = std::invoke_result_t<Writer&, const decltype(last)&, std::size_t, S>;
    if constexpr (std::is_convertible_v<R, std::string>) {
      what += "; " + std::string(writer(last, last_step, last_time));
    } else {
      writer(last, last_step, last_time);
      what += "; last good state: step " + std::to_string(last_step);
    }
    throw guard_error(what, v.step, v.particle, v.field, static_cast<double>(v.value), last_step);
  };
  if (auto v = check(s, limits, dt)) fail(*v);
  for (std::size_t k = 1; k <= n_steps; ++k) {
    dt = s.step();
    if (k % limits.check_every != 0 && k != n_steps) continue;
    if (auto v = check(s, limits, dt)) fail(*v);
    last = s.particles();
    last_step = s.step_count();
    last_time = s.time();
  }
  return n_steps;
}

}  // namespace iksph
