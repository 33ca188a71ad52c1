// Basic vocabulary types: fixed-size Eigen vectors and tensors, indices.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace iksph {

/// Index type of particles and neighbour lists (4 bytes keeps lists slim).
using index_type = std::uint32_t;

/// Position, velocity, acceleration in `Dim` dimensions.
template <class Scalar, int Dim>
using vector_t = Eigen::Matrix<Scalar, Dim, 1>;

/// Second-order tensor (stress, velocity gradient) in `Dim` dimensions.
template <class Scalar, int Dim>
using tensor_t = Eigen::Matrix<Scalar, Dim, Dim>;

/// Supported spatial dimensions: 2 (plane strain, unit thickness) and 3.
template <int Dim>
concept SpatialDimension = (Dim == 2 || Dim == 3);

}  // namespace iksph
