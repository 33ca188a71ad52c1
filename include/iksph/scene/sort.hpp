// Spatial sort of particles: real particles reordered by grid cell so that neighbours are close
// in memory (counting sort; cells in row-major or Morton order).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "iksph/base/particles.hpp"
#include "iksph/base/types.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/scene/block.hpp"

namespace iksph::scene {

/// Order of the cells in `sort_by_cell`.
enum class cell_order {
  row_major,  ///< first axis fastest (the order of iksph::cell_list and of make_block)
  morton,     ///< Z-order curve over the cell coordinates (better locality in every direction)
};

/// A reordering of a particle set: `old_of_new[k]` is the index before the sort of the particle
/// now at k, `new_of_old` its inverse. Both have one entry per particle (real and boundary);
/// boundary particles map to themselves.
struct permutation {
  std::vector<index_type> old_of_new;
  std::vector<index_type> new_of_old;

  [[nodiscard]] std::size_t size() const noexcept { return old_of_new.size(); }

  /// Reorders a per-particle array `a` (of size() entries, or of the n_real first entries only:
  /// the real particles are a prefix, so any shorter array covering them works) like the set.
  /// Throws std::invalid_argument if `a` is longer than the permutation or cuts a reordered
  /// particle off.
  template <class T, class Alloc>
  void apply(std::vector<T, Alloc>& a) const {
    if (a.size() > size())
      throw std::invalid_argument("permutation::apply: the array has " + std::to_string(a.size()) +
                                  " entries, more than the " + std::to_string(size()) +
                                  " particles");
    for (std::size_t k = a.size(); k < size(); ++k)
      if (old_of_new[k] != k)
        throw std::invalid_argument(
            "permutation::apply: the array has " + std::to_string(a.size()) +
            " entries and does not cover every reordered particle (at least n_real needed)");
    std::vector<T, Alloc> out;
    out.reserve(a.size());
    for (std::size_t k = 0; k < a.size(); ++k) out.push_back(std::move(a[old_of_new[k]]));
    a.swap(out);
  }

  /// Maps stored particle indices (e.g. stress_layer::partner) from old to new numbering.
  /// Throws std::invalid_argument for an index out of range.
  void remap_indices(std::vector<index_type>& idx) const {
    for (index_type& i : idx) {
      if (i >= size())
        throw std::invalid_argument("permutation::remap_indices: index " + std::to_string(i) +
                                    " out of range [0, " + std::to_string(size()) + ")");
      i = new_of_old[i];
    }
  }
};

namespace detail {

/// Spreads the low 32 bits of v so that bit b lands on bit `stride * b` (stride 2 or 3).
inline std::uint64_t spread_bits(std::uint64_t v, int stride) {
  std::uint64_t out = 0;
  const int bits = stride == 2 ? 32 : 21;
  for (int b = 0; b < bits; ++b) out |= ((v >> b) & 1u) << (stride * b);
  return out;
}

}  // namespace detail

/// Reorders the real particles `[0, n_real)` of `ps` by the grid cell of their position, cells of
/// edge `cell_size` (m) over the particles' bounding box, visited in `order`; within a cell the
/// previous order is kept (stable counting sort), so the result is deterministic. Boundary
/// particles stay after the real ones, in their own order. Every per-particle field moves
/// together (x, v, mass, rho, p, tau, tau_zz, e, fixed, state, x0).
///
/// The cell size is doubled until the grid has at most 4 n_real + 16 cells (memory O(N)). A good
/// choice is the particle spacing dx (slightly less, so lattice sites do not sit on cell faces):
/// about one particle per cell, so the order follows the space-filling curve of the cells.
/// Cells as wide as the neighbour radius also keep each particle's neighbours in the 3^Dim cells
/// around it, but leave the order within a cell as it was (measured in benchmarks/bench_sort.cpp:
/// a shuffled 1e5 block sorted with radius-wide cells steps about 2x slower than one sorted
/// with dx-wide cells, which matches the lattice order).
///
/// Returns the permutation. Indices stored outside the set must be remapped with it: a
/// stress_layer built before the sort with `remap(layer, perm)` (its `partner` entries are real
/// particle indices; `sigma_particle` is per boundary particle and needs nothing), other
/// per-particle arrays (e.g. scene::domain_marks) with `perm.apply(array)`. A lattice_block's
/// `site` table is remapped by the `lattice_block` overload. Alternatively sort before
/// add_stress_layer, through that overload, and nothing else needs remapping.
///
/// Throws std::invalid_argument for a non-finite or non-positive `cell_size`, for inconsistent
/// field sizes (particle_set::validate), or for more particles than index_type holds.
template <int Dim, class Scalar>
  requires SpatialDimension<Dim> permutation sort_by_cell(
      particle_set<Dim, Scalar>& ps, Scalar cell_size, cell_order order = cell_order::row_major) {
    if (!(cell_size > 0) || !std::isfinite(cell_size))
      throw std::invalid_argument("sort_by_cell: 'cell_size' must be finite and > 0 m");
    ps.validate();
    const std::size_t n = ps.size(), nr = ps.n_real;
    if (n > std::size_t(std::numeric_limits<index_type>::max()))
      throw std::invalid_argument("sort_by_cell: more particles than index_type can number");

    // Grid over the real particles' bounding box.
    std::array<double, Dim> lo{}, hi{};
    for (int d = 0; d < Dim; ++d) lo[d] = hi[d] = static_cast<double>(ps.x[0][d]);
    for (std::size_t i = 1; i < nr; ++i)
      for (int d = 0; d < Dim; ++d) {
        lo[d] = std::min(lo[d], static_cast<double>(ps.x[i][d]));
        hi[d] = std::max(hi[d], static_cast<double>(ps.x[i][d]));
      }
    double edge = static_cast<double>(cell_size);
    const double cap = 4.0 * static_cast<double>(nr) + 16.0;
    std::array<std::int64_t, Dim> dims{};
    for (;;) {
      double total = 1;
      for (int d = 0; d < Dim; ++d) total *= std::floor((hi[d] - lo[d]) / edge) + 1;
      if (total <= cap) break;
      edge *= 2;
    }
    std::int64_t cells = 1;
    for (int d = 0; d < Dim; ++d) {
      dims[d] = static_cast<std::int64_t>(std::floor((hi[d] - lo[d]) / edge)) + 1;
      cells *= dims[d];
    }

    // Rank of each cell in the visiting order (identity for row-major).
    std::vector<std::int64_t> rank;
    if (order == cell_order::morton) {
      std::vector<std::uint64_t> code(static_cast<std::size_t>(cells));
      std::array<std::int64_t, Dim> c{};
      for (std::int64_t k = 0; k < cells; ++k) {
        std::int64_t rest = k;
        std::uint64_t z = 0;
        for (int d = 0; d < Dim; ++d) {
          c[d] = rest % dims[d];
          rest /= dims[d];
          z |= detail::spread_bits(static_cast<std::uint64_t>(c[d]), Dim) << d;
        }
        code[static_cast<std::size_t>(k)] = z;
      }
      std::vector<std::int64_t> by_code(static_cast<std::size_t>(cells));
      std::iota(by_code.begin(), by_code.end(), std::int64_t(0));
      std::sort(by_code.begin(), by_code.end(), [&](std::int64_t a, std::int64_t b) {
        return code[static_cast<std::size_t>(a)] < code[static_cast<std::size_t>(b)];
      });
      rank.resize(static_cast<std::size_t>(cells));
      for (std::int64_t r = 0; r < cells; ++r)
        rank[static_cast<std::size_t>(by_code[static_cast<std::size_t>(r)])] = r;
    }

    // Counting sort of the real particles by cell rank.
    std::vector<std::int64_t> key(nr);
    for (std::size_t i = 0; i < nr; ++i) {
      std::int64_t linear = 0, stride = 1;
      for (int d = 0; d < Dim; ++d) {
        double c = std::floor((static_cast<double>(ps.x[i][d]) - lo[d]) / edge);
        c = std::clamp(c, 0.0, static_cast<double>(dims[d] - 1));
        linear += static_cast<std::int64_t>(c) * stride;
        stride *= dims[d];
      }
      key[i] = rank.empty() ? linear : rank[static_cast<std::size_t>(linear)];
    }
    std::vector<std::size_t> start(static_cast<std::size_t>(cells) + 1, 0);
    for (std::size_t i = 0; i < nr; ++i) ++start[static_cast<std::size_t>(key[i]) + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    permutation perm;
    perm.old_of_new.resize(n);
    perm.new_of_old.resize(n);
    for (std::size_t i = 0; i < nr; ++i)
      perm.old_of_new[start[static_cast<std::size_t>(key[i])]++] = static_cast<index_type>(i);
    for (std::size_t i = nr; i < n; ++i) perm.old_of_new[i] = static_cast<index_type>(i);
    for (std::size_t k = 0; k < n; ++k)
      perm.new_of_old[perm.old_of_new[k]] = static_cast<index_type>(k);

    // Guard: a field added to particle_set must be permuted here too.
    // (11 std::vector fields and n_real; every std::vector has the same size.)
    static_assert(
        sizeof(particle_set<Dim, Scalar>) == 11 * sizeof(std::vector<Scalar>) + sizeof(std::size_t),
        "particle_set gained or lost a field: update scene::sort_by_cell");
    perm.apply(ps.x);
    perm.apply(ps.v);
    perm.apply(ps.mass);
    perm.apply(ps.rho);
    perm.apply(ps.p);
    perm.apply(ps.tau);
    if constexpr (Dim == 2) perm.apply(ps.tau_zz);
    perm.apply(ps.e);
    perm.apply(ps.fixed);
    perm.apply(ps.state);
    perm.apply(ps.x0);
    return perm;
  }

/// Sorts the particles of a lattice block (as above) and remaps its `site` table. Call it before
/// add_stress_layer, so that the layer's partners are found in the new order and nothing else
/// needs remapping.
template <int Dim, class Scalar>
  requires SpatialDimension<Dim> permutation sort_by_cell(
      lattice_block<Dim, Scalar>& b, Scalar cell_size, cell_order order = cell_order::row_major) {
    permutation perm = sort_by_cell(b.particles, cell_size, order);
    for (std::int64_t& s : b.site)
      if (s >= 0) s = perm.new_of_old[static_cast<std::size_t>(s)];
    return perm;
  }

/// Remaps the partner indices of a stress layer built before `sort_by_cell` (see there).
template <int Dim, class Scalar>
void remap(stress_layer<Dim, Scalar>& layer, const permutation& perm) {
  perm.remap_indices(layer.partner);
}

}  // namespace iksph::scene
