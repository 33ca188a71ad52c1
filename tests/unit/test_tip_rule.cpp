// The crack-tip rule (core/tip_pass.hpp) on a lattice whose crack faces are displaced by LEFM's
// near-tip opening, w(r) = (8 K / E') sqrt(r / (2 pi)): the rule reads K back exactly, breaks
// one particle ahead of each end when K >= K_Ic and none below, picks the particle ahead whose
// continued crack plane carries the largest normal stress, and never fires at a crack's middle or
// at a cavity (a well's water).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/base/neighbour_list.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/base/state.hpp"
#include "iksph/contact/coulomb.hpp"
#include "iksph/core/tip_pass.hpp"

namespace {

using V = iksph::vector_t<double, 2>;
constexpr double pi = 3.14159265358979323846;
constexpr double dx = 0.01, ep = 17.3e9;

/// What tip_verdicts reads of an engine (core/engine.hpp).
struct fake_engine {
  using scalar_type = double;
  static constexpr int dimension = 2;
  using vector_type = V;
  using tensor_type = iksph::tensor_t<double, 2>;
  using contact_type = iksph::coulomb_contact<2>;
  iksph::particle_set<2, double> ps;
  iksph::neighbour_list nl;
  struct {
    contact_type contact;
  } pol;
  std::vector<std::int64_t> partner_plus, partner_minus;
  double spacing = dx, t = 0;
  [[nodiscard]] bool intact(std::size_t i) const {
    return ps.state[i] == static_cast<std::uint8_t>(iksph::particle_state::intact);
  }
};

/// A 21 x 9 lattice (x in [-0.1, 0.1], y in [-0.04, 0.04]) whose row y = 0 holds a crack over
/// |x| <= 0.04 (9 particles, open, normal +y, face partners above and below). The tips are half
/// a spacing beyond the ends, at x = +-0.045; every particle off the crack row moves by
/// +-w(x) / 2 along y, w the LEFM opening of stress intensity `k` at the nearer tip.
struct lattice {
  fake_engine e;
  std::size_t nx = 21, ny = 9;
  std::size_t at(int kx, int ky) const {  // kx in [-10, 10], ky in [-4, 4]
    return std::size_t(ky + 4) * nx + std::size_t(kx + 10);
  }
  explicit lattice(double k, bool cavity = false) {
    for (std::size_t jy = 0; jy < ny; ++jy)
      for (std::size_t jx = 0; jx < nx; ++jx)
        e.ps.add(V((double(jx) - 10) * dx, (double(jy) - 4) * dx), 2600 * dx * dx, 2600);
    const std::size_t n = e.ps.n_real;
    e.pol.contact.setup(n);
    e.pol.contact.set_tip_toughness(1, ep);  // replaced by each check
    e.partner_plus.assign(n, -1), e.partner_minus.assign(n, -1);
    for (int kx = -4; kx <= 4; ++kx) {
      const std::size_t i = at(kx, 0);
      e.ps.state[i] = static_cast<std::uint8_t>(iksph::particle_state::water);
      if (cavity)
        e.pol.contact.set_cavity(n, i);
      else
        e.pol.contact.set_crack_plane(n, i, V(0, 1));
      e.pol.contact.set_open(i, true);
      e.partner_plus[i] = std::int64_t(at(kx, 1)), e.partner_minus[i] = std::int64_t(at(kx, -1));
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double x = e.ps.x0[i][0], y = e.ps.x0[i][1];
      const double r = 0.045 - std::abs(x);
      if (y == 0 || r <= 0) continue;
      const double w = 8 * k / ep * std::sqrt(r / (2 * pi));
      e.ps.x[i][1] += (y > 0 ? 0.5 : -0.5) * w;
    }
    // Rows: every particle within 2.6 dx (brute force).
    e.nl.offsets.assign(1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && (e.ps.x0[j] - e.ps.x0[i]).norm() < 2.6 * dx)
          e.nl.indices.push_back(iksph::index_type(j));
      e.nl.offsets.push_back(iksph::index_type(e.nl.indices.size()));
    }
  }
  /// The particles the rule breaks at K_Ic = k_ic, in index order; their planes in `normals`.
  std::vector<std::size_t> broken(double k_ic, std::vector<V>* normals = nullptr) {
    e.pol.contact.set_tip_toughness(k_ic, ep);
    std::vector<std::size_t> out;
    for (const auto& [i, n] : iksph::detail::tip_verdicts(e)) {
      out.push_back(i);
      if (normals) normals->push_back(n);
    }
    return out;
  }
};

}  // namespace

TEST_CASE("the tip rule reads K from LEFM's opening and breaks one particle ahead of each end",
          "[tip]") {
  const double k = 1.2e6;
  lattice l(k);
  // The estimate: the openings 1.5, 2.5, 3.5 dx behind the tip fit w = A sqrt(r) exactly.
  const double est = iksph::detail::tip_stress_intensity(l.e, l.at(4, 0), V(1, 0));
  CHECK(est == Approx(k).epsilon(1e-9));
  CHECK(iksph::detail::tip_stress_intensity(l.e, l.at(-4, 0), V(-1, 0)) == Approx(k).epsilon(1e-9));
  // Below K_Ic nothing breaks; at or above it, the particle straight ahead of each end (all
  // particles stress free: the first candidate in index order, the one on the crack line).
  CHECK(l.broken(1.001 * k).empty());
  std::vector<V> n;
  const auto b = l.broken(0.999 * k, &n);
  REQUIRE(b.size() == 2);
  CHECK(b[0] == l.at(-5, 0));
  CHECK(b[1] == l.at(5, 0));
  CHECK((n[0] - V(0, 1)).norm() < 1e-12);  // the parent's plane, continued
  CHECK((n[1] - V(0, 1)).norm() < 1e-12);
}

TEST_CASE("the tip rule turns the crack where the stress opening its continued plane is largest",
          "[tip]") {
  lattice l(1.2e6);
  // The upper diagonal particle ahead of the right end carries the largest tension.
  l.e.ps.tau[l.at(5, 0)] << 1e6, 0, 0, 1e6;
  l.e.ps.tau[l.at(5, 1)] << 3e6, 0, 0, 3e6;
  l.e.ps.tau[l.at(5, -1)] << 2e6, 0, 0, 2e6;
  std::vector<V> n;
  const auto b = l.broken(1e6, &n);
  REQUIRE(b.size() == 2);
  CHECK(b[0] == l.at(-5, 0));
  CHECK(b[1] == l.at(5, 1));
  // The new crack runs from the end at (4, 0) to (5, 1): its plane's normal is across that.
  CHECK((n[1] - V(-1, 1).normalized()).norm() < 1e-12);
  // Particles across the crack's faces or two spacings ahead are never candidates.
  l.e.ps.tau[l.at(4, 1)] << 9e6, 0, 0, 9e6;
  l.e.ps.tau[l.at(6, 0)] << 9e6, 0, 0, 9e6;
  const auto c = l.broken(1e6);
  REQUIRE(c.size() == 2);
  CHECK(c[1] == l.at(5, 1));
}

TEST_CASE("the tip rule judges a particle ahead by the normal stress on its continued plane",
          "[tip]") {
  lattice l(1.2e6);
  // Straight ahead: sigma_yy = 2 MPa opens the continued plane (normal +y). The diagonal carries
  // the larger principal stress, 4 MPa along x, but none of it acts across its plane (normal
  // (-1, 1) / sqrt 2: sigma_nn = (sxx + syy) / 2 - sxy = 0). A choice by the largest principal
  // stress would turn the crack there; the rule keeps it straight.
  l.e.ps.tau[l.at(5, 0)] << 0, 0, 0, 2e6;
  l.e.ps.tau[l.at(5, 1)] << 4e6, 0, 0, -4e6;
  l.e.ps.tau[l.at(5, -1)] << 4e6, 0, 0, -4e6;
  std::vector<V> n;
  const auto b = l.broken(1e6, &n);
  REQUIRE(b.size() == 2);
  CHECK(b[1] == l.at(5, 0));
  CHECK((n[1] - V(0, 1)).norm() < 1e-12);
}

TEST_CASE("the tip rule ignores a cavity, however open", "[tip]") {
  lattice l(5e6, true);  // the same row of water, but a well's cavity
  CHECK(l.broken(1e3).empty());
}
