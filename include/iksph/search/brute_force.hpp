// O(N^2) all-pairs neighbour search: the reference the fast searches are tested against.
#pragma once

#include <concepts>
#include <cstddef>
#include <span>

#include "iksph/base/neighbour_list.hpp"
#include "iksph/base/types.hpp"
#include "iksph/search/concept.hpp"

namespace iksph {

/// Tests every query particle against every particle. Stateless.
template <int Dim, class Scalar = double>
  requires SpatialDimension<Dim> && std::floating_point<Scalar>
struct brute_force {
  static constexpr const char* name = "brute_force";

  /// Fills `out` as specified by NeighbourSearch (positions and radius in m).
  void build(std::span<const vector_t<Scalar, Dim>> x, std::size_t n_query, Scalar radius,
             neighbour_list& out) const {
    detail::check_search_arguments<Scalar, Dim>(x, n_query, radius);
    const Scalar radius_sq = radius * radius;
    const auto n = static_cast<index_type>(x.size());
    detail::assemble_rows(n_query, out, [&](index_type i, auto&& emit) {
      const vector_t<Scalar, Dim>& xi = x[i];
      for (index_type j = 0; j < n; ++j) {
        if (j != i && detail::within_radius<Scalar, Dim>(xi, x[j], radius_sq)) {
          emit(j);
        }
      }
    });
  }
};

static_assert(NeighbourSearch<brute_force<2>, double, 2>);
static_assert(NeighbourSearch<brute_force<3>, double, 3>);

}  // namespace iksph
