// Linked-cell neighbour search: counting sort of particles into a uniform grid.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "iksph/base/neighbour_list.hpp"
#include "iksph/base/types.hpp"
#include "iksph/search/concept.hpp"

namespace iksph {

/// Cell-list search: bins all particles into cubic cells at least `radius`
/// wide and tests each query particle against the 3^Dim cells around its own
/// (including its own cell).
///
/// Cells are `(1 + cell_margin) * radius` wide, the margin absorbing rounding
/// in the binning so no pair accepted by the exact criterion is missed. The
/// cell size is doubled until the grid has at most `4 * x.size() + 16` cells,
/// so memory stays O(N) for sparse or far-spread points. Binning uses double
/// and 64-bit cell indices. A cell-ordered copy of the positions keeps the
/// candidate reads contiguous. The member buffers are reused: once their
/// capacities suffice, `build` allocates nothing (given `out` also reused).
template <int Dim, class Scalar = double>
  requires SpatialDimension<Dim> && std::floating_point<Scalar>
struct cell_list {
  static constexpr const char* name = "cell_list";

  /// Relative widening of the cells beyond the radius.
  static constexpr double cell_margin = 1e-4;

  /// Fills `out` as specified by NeighbourSearch (positions and radius in m).
  void build(std::span<const vector_t<Scalar, Dim>> x, std::size_t n_query, Scalar radius,
             neighbour_list& out) {
    detail::check_search_arguments<Scalar, Dim>(x, n_query, radius);
    bin(x, radius);
    const Scalar radius_sq = radius * radius;
    detail::assemble_rows(n_query, out, [&](index_type i, auto&& emit) {
      const vector_t<Scalar, Dim>& xi = x[i];
      for_each_adjacent_range(cell_of_[i], [&](index_type begin, index_type end) {
        for (index_type p = begin; p < end; ++p) {
          const index_type j = order_[p];
          if (j != i && detail::within_radius<Scalar, Dim>(xi, sorted_x_[p], radius_sq)) {
            emit(j);
          }
        }
      });
    });
  }

  /// Permutation of all particles of the last build sorted by cell (cells in
  /// linear order, first axis fastest; ascending index within a cell).
  [[nodiscard]] std::span<const index_type> order() const noexcept { return order_; }

  /// Edge length of the cells of the last build (m).
  [[nodiscard]] double cell_size() const noexcept { return cell_size_; }

  /// Number of cells of the last build.
  [[nodiscard]] std::size_t cell_count() const noexcept {
    return cell_start_.empty() ? 0 : cell_start_.size() - 1;
  }

 private:
  using real_vector = Eigen::Matrix<double, Dim, 1>;
  using cell_vector = Eigen::Matrix<std::int64_t, Dim, 1>;

  /// Cells along one axis of extent `extent` for edge `h`; `cap + 1` if too many.
  static double cells_along(double extent, double h, double cap) {
    if (!std::isfinite(extent)) {
      return 1.0;  // one cell along this axis is always correct
    }
    const double q = extent / h;
    return q < cap ? std::floor(q) + 1.0 : cap + 1.0;
  }

  /// Chooses the grid, then counting-sorts all particles by cell.
  void bin(std::span<const vector_t<Scalar, Dim>> x, Scalar radius) {
    const std::size_t n = x.size();
    cell_of_.resize(n);
    order_.resize(n);
    lo_.setZero();
    dims_.setOnes();
    cell_size_ = static_cast<double>(radius) * (1.0 + cell_margin);

    real_vector hi = real_vector::Zero();
    if (n > 0) {
      for (int d = 0; d < Dim; ++d) {
        lo_[d] = hi[d] = static_cast<double>(x[0][d]);
      }
    }
    for (std::size_t p = 1; p < n; ++p) {
      for (int d = 0; d < Dim; ++d) {
        const auto v = static_cast<double>(x[p][d]);
        lo_[d] = std::min(lo_[d], v);
        hi[d] = std::max(hi[d], v);
      }
    }

    const double cap = 4.0 * static_cast<double>(n) + 16.0;
    real_vector along;
    for (;;) {
      double total = 1.0;
      for (int d = 0; d < Dim; ++d) {
        along[d] = cells_along(hi[d] - lo_[d], cell_size_, cap);
        total *= along[d];
      }
      if (total <= cap) {
        break;
      }
      cell_size_ *= 2.0;
    }
    std::int64_t cells = 1;
    for (int d = 0; d < Dim; ++d) {
      dims_[d] = static_cast<std::int64_t>(along[d]);
      cells *= dims_[d];
    }

    cell_start_.assign(static_cast<std::size_t>(cells) + 1, 0);
    for (std::size_t p = 0; p < n; ++p) {
      cell_of_[p] = cell_index(x[p]);
      ++cell_start_[static_cast<std::size_t>(cell_of_[p])];
    }
    index_type running = 0;
    for (index_type& c : cell_start_) {
      const index_type count = c;
      c = running;
      running += count;
    }
    for (std::size_t p = 0; p < n; ++p) {
      order_[cell_start_[static_cast<std::size_t>(cell_of_[p])]++] = static_cast<index_type>(p);
    }
    for (std::size_t c = cell_start_.size() - 1; c > 0; --c) {
      cell_start_[c] = cell_start_[c - 1];
    }
    cell_start_[0] = 0;
    sorted_x_.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
      sorted_x_[p] = x[order_[p]];
    }
  }

  /// Linear cell index of a position (first axis fastest), clamped to the grid.
  [[nodiscard]] std::int64_t cell_index(const vector_t<Scalar, Dim>& xp) const {
    std::int64_t linear = 0;
    std::int64_t stride = 1;
    for (int d = 0; d < Dim; ++d) {
      if (dims_[d] > 1) {
        double c = std::floor((static_cast<double>(xp[d]) - lo_[d]) / cell_size_);
        c = std::clamp(c, 0.0, static_cast<double>(dims_[d] - 1));
        linear += static_cast<std::int64_t>(c) * stride;
      }
      stride *= dims_[d];
    }
    return linear;
  }

  /// Calls `f(begin, end)` with the `order_` ranges covering the 3^Dim block
  /// of cells around `cell`: the (up to) three cells adjacent along the first
  /// axis are consecutive in `order_`, so each of the 3^(Dim-1) rows is one range.
  template <class F>
  void for_each_adjacent_range(std::int64_t cell, const F& f) const {
    cell_vector c;
    for (int d = 0; d < Dim; ++d) {
      c[d] = cell % dims_[d];
      cell /= dims_[d];
    }
    const std::int64_t first = std::max<std::int64_t>(c[0] - 1, 0);
    const std::int64_t last = std::min<std::int64_t>(c[0] + 1, dims_[0] - 1);
    constexpr int rows = Dim == 2 ? 3 : 9;
    for (int s = 0; s < rows; ++s) {
      int digits = s;
      std::int64_t row = 0;
      std::int64_t stride = dims_[0];
      bool inside = true;
      for (int d = 1; d < Dim && inside; ++d) {
        const std::int64_t cd = c[d] + digits % 3 - 1;
        digits /= 3;
        inside = cd >= 0 && cd < dims_[d];
        row += cd * stride;
        stride *= dims_[d];
      }
      if (inside) {
        f(cell_start_[static_cast<std::size_t>(row + first)],
          cell_start_[static_cast<std::size_t>(row + last + 1)]);
      }
    }
  }

  std::vector<index_type> order_;       // particles sorted by cell
  std::vector<index_type> cell_start_;  // cell k owns order_[cell_start_[k], cell_start_[k+1])
  std::vector<vector_t<Scalar, Dim>> sorted_x_;  // positions in cell order (exact copies)
  std::vector<std::int64_t> cell_of_;            // linear cell of each particle
  real_vector lo_ = real_vector::Zero();         // grid origin (m)
  cell_vector dims_ = cell_vector::Ones();       // cells along each axis
  double cell_size_ = 0.0;                       // cell edge (m)
};

static_assert(NeighbourSearch<cell_list<2>, double, 2>);
static_assert(NeighbourSearch<cell_list<3>, double, 3>);

}  // namespace iksph
