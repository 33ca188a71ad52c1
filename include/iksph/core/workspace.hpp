// The stepper's per-particle arrays, in one place that a checkpoint can visit field by field.
#pragma once

#include <vector>

#include "iksph/base/types.hpp"

namespace iksph {

/// The per-particle arrays the engine computes each step (not the particle set's own fields,
/// not the state that policies own). Arrays of a switched-off feature stay empty.
template <class Scalar, int Dim>
struct workspace {
  using vector_type = vector_t<Scalar, Dim>;
  using tensor_type = tensor_t<Scalar, Dim>;

  std::vector<vector_type> a;        ///< acceleration of real particles, m/s^2
  std::vector<tensor_type> l;        ///< velocity gradient of real particles, 1/s
  std::vector<tensor_type> s;        ///< stress as the momentum form stores it (sigma B / rho^2)
  std::vector<tensor_type> b;        ///< B of real particles (correction or moving ghosts only)
  std::vector<Scalar> vol;           ///< m / rho of all particles, m^Dim
  std::vector<Scalar> heat;          ///< heating rate of the pair terms (energy EOS only), W/kg
  std::vector<vector_type> x_build;  ///< positions at the last neighbour-list build, m
  /// Pressure moment Q = Mgp C of real particles (moving ghosts whose rule balances the
  /// pressure only), Pa: written by the velocity-gradient pass and read into the stored stress
  /// of the same step; not saved (the stored stress that holds it is).
  std::vector<tensor_type> q;

  /// Visits every array by name (base/hooks.hpp); const: to save, non-const: to restore.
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
  static void visit(Self& w, V& v) {
    v("acceleration", w.a), v("velocity_gradient", w.l), v("stored_stress", w.s);
    v("correction", w.b), v("volume", w.vol), v("heat", w.heat), v("x_build", w.x_build);
  }
};

}  // namespace iksph
