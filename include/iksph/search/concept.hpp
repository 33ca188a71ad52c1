// The NeighbourSearch concept and the argument checks shared by all searches.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "iksph/base/neighbour_list.hpp"
#include "iksph/base/types.hpp"

namespace iksph {

/// A fixed-radius neighbour search.
///
/// `n.build(x, n_query, radius, out)` fills `out` so that, for every query
/// particle `i` in `[0, n_query)`, row `i` lists, sorted ascending, every
/// `j` in `[0, x.size())` with `j != i` and
/// `(x[j] - x[i]).squaredNorm() < radius * radius` (strict, evaluated exactly
/// as written in `Scalar`, so two conforming searches agree bit-for-bit on
/// pairs at the radius). The query particles are the first `n_query` entries
/// of `x`; the rest (e.g. boundary particles) appear only as neighbours.
///
/// Units: positions `x` and `radius` in m.
/// Preconditions: `radius > 0` and finite, all positions finite,
/// `n_query <= x.size()`, `x.size()` representable as `index_type`.
/// Otherwise `build` throws std::invalid_argument whose message names the
/// offending argument ("radius", "x" or "n_query"). A search also provides
/// `static constexpr const char* name`.
template <class N, class Scalar, int Dim>
concept NeighbourSearch = requires(N n, std::span<const vector_t<Scalar, Dim>> x,
                                   std::size_t n_query, Scalar radius, neighbour_list& out) {
  n.build(x, n_query, radius, out);
};

namespace detail {

/// Throws std::invalid_argument if the arguments violate the preconditions of
/// NeighbourSearch; the message names the argument.
template <class Scalar, int Dim>
void check_search_arguments(std::span<const vector_t<Scalar, Dim>> x, std::size_t n_query,
                            Scalar radius) {
  if (!(radius > Scalar(0)) || !std::isfinite(radius)) {
    throw std::invalid_argument("iksph search: radius must be positive and finite, got " +
                                std::to_string(static_cast<double>(radius)));
  }
  if (x.size() > std::numeric_limits<index_type>::max()) {
    throw std::invalid_argument("iksph search: x has more particles than index_type can count");
  }
  if (n_query > x.size()) {
    throw std::invalid_argument("iksph search: n_query (" + std::to_string(n_query) +
                                ") exceeds the size of x (" + std::to_string(x.size()) + ")");
  }
  for (std::size_t p = 0; p < x.size(); ++p) {
    if (!x[p].allFinite()) {
      throw std::invalid_argument("iksph search: x[" + std::to_string(p) + "] is not finite");
    }
  }
}

/// The neighbour criterion of NeighbourSearch, written once so every search
/// evaluates the identical expression.
template <class Scalar, int Dim>
[[nodiscard]] inline bool within_radius(const vector_t<Scalar, Dim>& xi,
                                        const vector_t<Scalar, Dim>& xj, Scalar radius_sq) {
  return (xj - xi).squaredNorm() < radius_sq;
}

}  // namespace detail
}  // namespace iksph
