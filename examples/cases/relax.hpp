// Dynamic relaxation of a validation case: run until the stresses stop changing.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace iksph::cases {

/// How a relaxation ended.
struct relax_result {
  bool settled = false;    ///< the change fell below the tolerance before max_steps
  double last_change = 0;  ///< largest | |sigma_i| change | over the last check, Pa
};

/// Advances `s` in chunks of `check_every` steps until the largest change of |sigma_i| (the
/// Frobenius norm of each real particle's stress) between two checks is below `tolerance` Pa, or
/// until `max_steps`. Throws std::runtime_error naming the particle and step if a stress is not
/// finite (a diverged run stops with a message, not with NaN errors).
template <class Stepper>
relax_result relax_until_settled(Stepper& s, std::size_t check_every, std::size_t max_steps,
                                 double tolerance) {
  const auto& ps = s.particles();
  std::vector<double> last(ps.n_real);
  for (std::size_t i = 0; i < ps.n_real; ++i) last[i] = ps.stress(i).norm();
  relax_result res;
  while (s.step_count() < max_steps) {
    s.run(std::min(check_every, max_steps - s.step_count()));
    double change = 0;
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const double v = ps.stress(i).norm();
      if (!std::isfinite(v))
        throw std::runtime_error("relax_until_settled: the stress of particle " +
                                 std::to_string(i) + " is not finite at step " +
                                 std::to_string(s.step_count()));
      change = std::max(change, std::abs(v - last[i]));
      last[i] = v;
    }
    res.last_change = change;
    if (change < tolerance) {
      res.settled = true;
      break;
    }
  }
  return res;
}

}  // namespace iksph::cases
