// ctest-filter: /100$
// Issue #18 stage 2, measured before it is built: does the clean velocity-gradient sweep gain from
// SIMD groups of translation-invariant rows? On the paper's HF-NF model (bench::paper_model, one
// step taken so the list is built), a row i heads a group when rows i .. i+3 have the same length
// and row i+l's q-th entry is row i's plus l: the four rows then share one loop over q, lane l
// taking particle i+l and neighbour j+l, every neighbour datum a contiguous load of four. The
// group kernel here is a prototype in GCC's vector extensions (portable across GCC's targets, no
// intrinsics; __builtin_shuffle is GCC's, Clang spells it __builtin_shufflevector), computing per
// lane the library's arithmetic in the library's order
// (core/pair_sweeps.hpp clean_velocity_gradient, the cubic spline's gradient_over_r), so it must
// give the same bits where the compiler contracts neither into FMAs (the default x86-64 build:
// bitwise_same = 1). With -march=native the two contract differently and g, rounded to float,
// flips by one float ulp: about 1e-7 of the largest entry of any row; the check then (a lane or
// index bug gives O(1)) allows 1e-6 of it, and max_rel_diff reports it. Without FMA (__FMA__ not
// defined) it asks for identical bits.
//   BM_vg_rows/N    the library's sweep over every clean row (the reference)
//   BM_vg_groups/N  groups where they form, the library's sweep for the other clean rows
// Counters: grouped (share of the rows in groups), entries per row. Self-check: the group path's
// a and g against the reference (SkipWithError when off). Figures: docs/performance.md.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "iksph/core/pair_sweeps.hpp"

#include "bench_common.hpp"

namespace {

using S = double;
using T2 = iksph::tensor_t<S, 2>;
typedef double v4d __attribute__((vector_size(32)));
typedef long long v4l __attribute__((vector_size(32)));

struct vg_case {
  std::vector<S> x, v, vol;
  std::vector<std::size_t> off;
  std::vector<iksph::index_type> ind;
  std::vector<std::uint8_t> clean, lead;  // lead: row i heads a group of 4
  S h = 0, support2 = 0;
  // The cubic spline's constants, computed once as cubic_spline<2> computes them.
  S inv_h = 0, grad_s = 0, support = 0;
  std::size_t n = 0, grouped = 0;
};

vg_case make_case(int cells) {
  auto s = bench::paper_model<bench::full_2p>(cells);
  s.step();
  const auto& ps = s.particles();
  const auto& nl = s.neighbours();
  vg_case c;
  c.n = ps.n_real;
  const std::size_t all = ps.x.size();
  c.x.resize(2 * all), c.v.resize(2 * all), c.vol.resize(all);
  for (std::size_t i = 0; i < all; ++i) {
    for (int d = 0; d < 2; ++d) c.x[2 * i + d] = ps.x[i][d], c.v[2 * i + d] = ps.v[i][d];
    c.vol[i] = ps.mass[i] / ps.rho[i];
  }
  c.off.assign(nl.offsets.begin(), nl.offsets.end());
  c.ind.assign(nl.indices.begin(), nl.indices.end());
  c.h = s.policy().kernel.h();
  c.support2 = s.policy().kernel.support() * s.policy().kernel.support();
  c.inv_h = S(1) / c.h;
  const S sigma = S(10) * c.inv_h * c.inv_h / (S(7) * std::numbers::pi_v<S>);
  c.grad_s = sigma * c.inv_h * c.inv_h, c.support = 2 * c.h;
  c.clean.assign(c.n, 0);
  for (std::size_t i = 0; i < c.n; ++i) {
    bool ok = ps.state[i] == 0;
    for (std::size_t q = c.off[i]; ok && q < c.off[i + 1]; ++q)
      ok = c.ind[q] >= c.n || ps.state[c.ind[q]] == 0;
    c.clean[i] = ok;
  }
  c.lead.assign(c.n, 0);
  for (std::size_t i = 0; i + 4 <= c.n;) {
    const std::size_t len = c.off[i + 1] - c.off[i];
    bool ok = c.clean[i] != 0;
    for (std::size_t l = 1; ok && l < 4; ++l) {
      ok = c.clean[i + l] && c.off[i + l + 1] - c.off[i + l] == len;
      for (std::size_t q = 0; ok && q < len; ++q)
        ok = c.ind[c.off[i + l] + q] == c.ind[c.off[i] + q] + l;
    }
    for (std::size_t q = 0; ok && q < len; ++q) ok = c.ind[c.off[i] + q] + 4 <= all;
    if (ok) {
      c.lead[i] = 1, c.grouped += 4, i += 4;
    } else {
      ++i;
    }
  }
  return c;
}

// out = m ? a : b per lane (by reference: a 32-byte vector by value changes the ABI without AVX).
void blend(v4d& out, const v4l& m, const v4d& a, const v4d& b) {
  out = (v4d)(((v4l)a & m) | ((v4l)b & ~m));
}

// Four translation-invariant clean rows i0 .. i0+3 of length len: a (column-major 2 x 2) and g
// per lane, g written to the rows' own cache entries.
void group_velocity_gradient(const vg_case& c, std::size_t i0, float* g, S* a) {
  const std::size_t len = c.off[i0 + 1] - c.off[i0];
  const iksph::index_type* row = c.ind.data() + c.off[i0];
  const S inv_h = c.inv_h, grad_s = c.grad_s, support = c.support;
  v4d xi0 = {0, 0, 0, 0}, xi1 = xi0, vi0 = xi0, vi1 = xi0;
  for (int l = 0; l < 4; ++l) {
    const std::size_t i = i0 + std::size_t(l);
    xi0[l] = c.x[2 * i], xi1[l] = c.x[2 * i + 1], vi0[l] = c.v[2 * i], vi1[l] = c.v[2 * i + 1];
  }
  const v4d zero = {0, 0, 0, 0}, one = {1, 1, 1, 1};
  v4d a00 = zero, a10 = zero, a01 = zero, a11 = zero;
  for (std::size_t q = 0; q < len; ++q) {
    const std::size_t j = row[q];
    v4d p0, p1, u0, u1, vj;
    std::memcpy(&p0, c.x.data() + 2 * j, sizeof p0);
    std::memcpy(&p1, c.x.data() + 2 * j + 4, sizeof p1);
    std::memcpy(&u0, c.v.data() + 2 * j, sizeof u0);
    std::memcpy(&u1, c.v.data() + 2 * j + 4, sizeof u1);
    std::memcpy(&vj, c.vol.data() + j, sizeof vj);
    const v4l even = {0, 2, 4, 6}, odd = {1, 3, 5, 7};
    const v4d dx0 = xi0 - __builtin_shuffle(p0, p1, even);
    const v4d dx1 = xi1 - __builtin_shuffle(p0, p1, odd);
    const v4d dv0 = __builtin_shuffle(u0, u1, even) - vi0;
    const v4d dv1 = __builtin_shuffle(u0, u1, odd) - vi1;
    v4d r2 = dx0 * dx0;
    r2 += dx1 * dx1;
    v4d r = zero;
    for (int l = 0; l < 4; ++l) r[l] = std::sqrt(r2[l]);
    const v4d qr = r * inv_h;
    const v4d inner = grad_s * (S(-3) + S(2.25) * qr);
    v4d t = S(2) - qr;
    blend(t, t > zero, t, zero);
    const v4d outer = grad_s * S(-0.75) * t * t / qr;
    v4d gq;
    blend(gq, qr < one, inner, outer);
    blend(gq, r >= support, zero, gq);
    blend(gq, r2 >= c.support2, zero, gq);
    v4d gr = zero;
    for (int l = 0; l < 4; ++l) {
      const float f = static_cast<float>(gq[l]);
      g[std::size_t(l) * len + q] = f;
      gr[l] = f;
    }
    const v4d vg = vj * gr, w0 = vg * dx0, w1 = vg * dx1;
    a00 += dv0 * w0, a10 += dv1 * w0, a01 += dv0 * w1, a11 += dv1 * w1;
  }
  for (int l = 0; l < 4; ++l) {
    S* const al = a + 4 * std::size_t(l);
    al[0] = a00[l], al[1] = a10[l], al[2] = a01[l], al[3] = a11[l];
  }
}

void library_row(const vg_case& c, const iksph::cubic_spline<2>& kernel, std::size_t i, float* g,
                 S* a_out) {
  const iksph::detail::sweep_arrays<S, 2> arrays{c.x.data(), c.v.data(), c.vol.data(),
                                                 nullptr,    nullptr,    nullptr};
  const S support2 = c.support2;
  const auto gradient = [&](S r2) -> S {
    if (r2 >= support2) return 0;
    return static_cast<float>(kernel.gradient_over_r(std::sqrt(r2)));
  };
  T2 a, m;
  iksph::detail::clean_velocity_gradient<false>(arrays, i, c.ind.data() + c.off[i],
                                                c.off[i + 1] - c.off[i], g, gradient, a, m);
  a_out[0] = a(0, 0), a_out[1] = a(1, 0), a_out[2] = a(0, 1), a_out[3] = a(1, 1);
}

void sweep(const vg_case& c, bool groups, std::vector<float>& g, std::vector<S>& a) {
  const iksph::cubic_spline<2> kernel(c.h);
  for (std::size_t i = 0; i < c.n;) {
    if (groups && c.lead[i]) {
      group_velocity_gradient(c, i, g.data() + c.off[i], a.data() + 4 * i);
      i += 4;
      continue;
    }
    if (c.clean[i]) library_row(c, kernel, i, g.data() + c.off[i], a.data() + 4 * i);
    ++i;
  }
}

std::string bench_groups_format(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

void bm_vg(benchmark::State& state, bool groups) {
  const vg_case c = make_case(static_cast<int>(state.range(0)));
  std::vector<float> g_ref(c.ind.size(), 0), g(c.ind.size(), 0);
  std::vector<S> a_ref(4 * c.n, 0), a(4 * c.n, 0);
  sweep(c, false, g_ref, a_ref);
  sweep(c, groups, g, a);
  // max |a - a_ref| over max |a_ref|, over all particles (far from the well a row's sum cancels
  // to round-off, where any change of contraction is O(1) of it)
  double d = 0, ref = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    d = std::max(d, std::abs(a[k] - a_ref[k])), ref = std::max(ref, std::abs(a_ref[k]));
  const double worst = ref > 0 ? d / ref : d;
  const bool same = std::memcmp(a.data(), a_ref.data(), a.size() * sizeof(S)) == 0 &&
                    std::memcmp(g.data(), g_ref.data(), g.size() * sizeof(float)) == 0;
#if defined(__FMA__)
  const bool ok = same || worst <= 1e-6;  // FMA contraction differs (top of file)
#else
  const bool ok = same;  // no FMA: the same arithmetic, the same bits
#endif
  if (!ok) {
    const std::string what =
        "the group path's velocity gradients differ from the library's rows by " +
        bench_groups_format(worst) + " of the largest entry";
    state.SkipWithError(what.c_str());
    return;
  }
  for (auto _ : state) {
    sweep(c, groups, g, a);
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.counters["grouped"] = static_cast<double>(c.grouped) / static_cast<double>(c.n);
  state.counters["entries_per_row"] =
      static_cast<double>(c.off[c.n] - c.off[0]) / static_cast<double>(c.n);
  state.counters["bitwise_same"] = same ? 1 : 0;
  state.counters["max_rel_diff"] = worst;
  state.counters["ns_per_entry"] = benchmark::Counter(
      static_cast<double>(c.off[c.n] - c.off[0]) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

[[maybe_unused]] const bool registered = [] {
  for (const int cells : {100, 300}) {
    benchmark::RegisterBenchmark("BM_vg_rows", bm_vg, false)
        ->Arg(cells)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_vg_groups", bm_vg, true)
        ->Arg(cells)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
