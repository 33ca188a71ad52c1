// Compressed-row neighbour list, the common output of all neighbour searches.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include "iksph/base/openmp.hpp"
#include "iksph/base/types.hpp"

namespace iksph {

/// Neighbours of the query particles in compressed-row (CSR) storage.
///
/// Row `i` (one per query particle) is `indices[offsets[i], offsets[i + 1])`.
/// Every row is sorted ascending and never contains `i` itself.
struct neighbour_list {
  /// Row starts, `size() + 1` entries, `offsets[0] == 0`.
  std::vector<index_type> offsets;
  /// All rows concatenated, `pair_count()` entries.
  std::vector<index_type> indices;

  /// Neighbours of query particle `i` (precondition: `i < size()`).
  [[nodiscard]] std::span<const index_type> neighbours(index_type i) const noexcept {
    return {indices.data() + offsets[i], std::size_t{offsets[i + 1]} - offsets[i]};
  }

  /// Same as `neighbours(i)`.
  [[nodiscard]] std::span<const index_type> operator()(index_type i) const noexcept {
    return neighbours(i);
  }

  /// Number of query particles (rows).
  [[nodiscard]] std::size_t size() const noexcept {
    return offsets.empty() ? 0 : offsets.size() - 1;
  }

  /// Number of stored (i, j) entries; each unordered pair of two query
  /// particles appears twice.
  [[nodiscard]] std::size_t pair_count() const noexcept { return indices.size(); }

  /// Exact equality of offsets and indices.
  friend bool operator==(const neighbour_list&, const neighbour_list&) = default;
};

namespace detail {

/// Fills `out` with `n_query` rows in two gather passes (count, exclusive
/// prefix sum, fill), then sorts each row.
///
/// `visit(i, emit)` must call `emit(j)` once for every neighbour `j` of `i`,
/// producing the same set on both calls. Each `i` writes only its own row, so
/// the result does not depend on the thread count. Reuses the capacity of
/// `out`. Throws std::length_error if the pair count exceeds `index_type`.
template <class Visit>
void assemble_rows(std::size_t n_query, neighbour_list& out, const Visit& visit) {
  out.offsets.resize(n_query + 1);
  out.offsets[0] = 0;
  const auto nq = static_cast<std::int64_t>(n_query);

  IKSPH_OMP_PARALLEL_FOR
  for (std::int64_t i = 0; i < nq; ++i) {
    index_type count = 0;
    visit(static_cast<index_type>(i), [&count](index_type) { ++count; });
    out.offsets[static_cast<std::size_t>(i) + 1] = count;
  }

  std::uint64_t total = 0;
  for (std::size_t i = 1; i <= n_query; ++i) {
    total += out.offsets[i];
    if (total > std::numeric_limits<index_type>::max()) {
      throw std::length_error("iksph::neighbour_list: pair count overflows index_type");
    }
    out.offsets[i] = static_cast<index_type>(total);
  }
  out.indices.resize(static_cast<std::size_t>(total));

  IKSPH_OMP_PARALLEL_FOR
  for (std::int64_t i = 0; i < nq; ++i) {
    index_type* const row = out.indices.data() + out.offsets[static_cast<std::size_t>(i)];
    index_type k = 0;
    visit(static_cast<index_type>(i), [row, &k](index_type j) { row[k++] = j; });
    std::sort(row, row + k);
  }
}

}  // namespace detail
}  // namespace iksph
