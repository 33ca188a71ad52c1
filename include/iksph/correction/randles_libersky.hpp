// Regularised kernel gradient correction (Randles & Libersky 1996, Bonet & Lok 1999).
#pragma once

#include <cmath>
#include <concepts>
#include <stdexcept>

#include <Eigen/SVD>

#include "iksph/base/types.hpp"
#include "iksph/correction/concept.hpp"

namespace iksph {

/// B = M^-1 with a regularised inverse: M = U S V^T, each singular value is
/// clamped below at `min_singular` before inversion (so B stays bounded at
/// sparse neighbourhoods: crack tips, corners). If M is not finite, B = I.
/// In a full support M = I, so min_singular is relative to 1. Default 0.25.
template <int Dim, std::floating_point Scalar = double>
  requires SpatialDimension<Dim>
struct randles_libersky {
  using scalar_type = Scalar;
  static constexpr int dimension = Dim;
  static constexpr bool enabled = true;
  using tensor_type = tensor_t<Scalar, Dim>;

  explicit randles_libersky(Scalar min_singular = Scalar(0.25)) : smin_(min_singular) {
    if (!(min_singular > 0 && min_singular <= 1))
      throw std::invalid_argument("randles_libersky: 'min_singular' must lie in (0, 1]");
  }

  [[nodiscard]] tensor_type correction_matrix(const tensor_type& m) const {
    if (!m.allFinite()) return tensor_type::Identity();
    Eigen::JacobiSVD<tensor_type> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    vector_t<Scalar, Dim> inv_s;
    for (int a = 0; a < Dim; ++a) inv_s[a] = 1 / std::max(svd.singularValues()[a], smin_);
    return svd.matrixV() * inv_s.asDiagonal() * svd.matrixU().transpose();
  }
  [[nodiscard]] Scalar min_singular() const noexcept { return smin_; }

 private:
  Scalar smin_;
};

static_assert(GradientCorrection<randles_libersky<2>>);
static_assert(GradientCorrection<randles_libersky<3>>);

}  // namespace iksph
