// The HF-NF model (paper Sect. 6.2) in one call: a lattice plate held by a confining stress
// layer, with wells, hydraulic and natural fractures marked by the domain search, started from
// the in-situ stress. Built the same way by the app, examples/cases/hfnf_case.hpp and the
// benchmarks.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "iksph/base/particles.hpp"
#include "iksph/base/state.hpp"
#include "iksph/base/types.hpp"
#include "iksph/boundary/stress_layer.hpp"
#include "iksph/scene/block.hpp"
#include "iksph/scene/fracture_network.hpp"
#include "iksph/scene/ring_well.hpp"

namespace iksph::scene {

/// The initial stress of the real particles of an HF-NF model.
enum class hfnf_initial_stress {
  none,     ///< stress free (the confining layer ramps the load in: hfnf_model::ramp_steps)
  uniform,  ///< the far field everywhere, sigma_zz = nu (sigma_xx + sigma_yy)
  kirsch,   ///< the plane-strain Kirsch field around the (one) well: kirsch_field
};

/// How a well's particles are laid out.
enum class well_layout {
  /// The well carved out of the square lattice (the paper's): a staircase wall, whose corners
  /// concentrate the hoop stress by up to +52%.
  lattice,
  /// Body fitted: concentric rings of particles (ring_well) out to hfnf_model::ring_extent well
  /// radii, blended into the lattice (its sites in the ring region left out); the water particles
  /// inside the well on rings too. The wall is a smooth circle, the first solid ring at
  /// r = a + dx/2.
  rings,
};

/// The stress the confining layer holds.
enum class hfnf_boundary_stress {
  far_field,  ///< the far field diag(-sigma_x, -sigma_y) on every boundary particle
  /// The plane-strain Kirsch field of the (one) well loaded by the current water pressure
  /// (kirsch_field with wall_pressure = p_l), at each boundary particle: the plate is a window
  /// of an infinite plate. hfnf_scene::boundary_kirsch gives the field; a driver updates the
  /// stepper's layer with it as p_l changes (hfnf_kirsch_layer::apply).
  kirsch,
};

/// Description of an HF-NF model: a rectangular plate on a square lattice, a fracture network,
/// the confining stresses and the initial stress. The defaults are the paper's (METHOD.md's
/// table): a 1 m x 1 m plate, rho0 = 2600 kg/m^3, nu = 0.14, 10/10 MPa, domain-search radius
/// 0.6 dx, the in-situ stress set initially; `dx`, `network` and `support` (or `layers`) have
/// to be given (paper_fracture_network() gives the paper's network).
template <class Scalar = double>
struct hfnf_model {
  box<2, Scalar> plate{vector_t<Scalar, 2>(Scalar(-0.5), Scalar(-0.5)),
                       vector_t<Scalar, 2>(Scalar(0.5), Scalar(0.5))};  ///< m
  Scalar dx = 0;                           ///< lattice spacing, m (each side a whole number of dx)
  Scalar density = 2600;                   ///< rho0, kg/m^3
  fracture_network<Scalar> network;        ///< wells, hydraulic and natural fractures, m
  Scalar search_radius_dx = Scalar(0.6);   ///< domain-search radius d / dx (paper Sect. 4.1)
  Scalar point_spacing_dx = Scalar(0.25);  ///< search-point spacing / dx (below 1)
  Scalar sigma_x = 10e6, sigma_y = 10e6;   ///< confining stresses, Pa, COMPRESSION positive
  std::size_t ramp_steps = 0;              ///< the confining layer's ramp, steps (0: at once)
  /// Rows of boundary particles outside each side; 0: boundary_layers(support, dx).
  int layers = 0;
  Scalar support = 0;  ///< kernel support radius, m (e.g. Config::kernel(h).support())
  hfnf_initial_stress initial = hfnf_initial_stress::uniform;
  Scalar poisson = Scalar(0.14);  ///< nu: sigma_zz of plane strain, and the Kirsch field
  /// Layout of each well (one entry per network.wells entry; empty: every well `lattice`).
  std::vector<well_layout> well_layouts;
  /// Ring wells: the ring region reaches out to about ring_extent well radii (ring_well::rings_for,
  /// at least 2 rings).
  Scalar ring_extent = Scalar(default_ring_extent);
  hfnf_boundary_stress boundary_stress = hfnf_boundary_stress::far_field;

  /// The layout of well k.
  [[nodiscard]] well_layout layout_of(std::size_t k) const {
    return k < well_layouts.size() ? well_layouts[k] : well_layout::lattice;
  }
  /// The rings of well k (meaningful when layout_of(k) is rings).
  [[nodiscard]] ring_well<Scalar> rings_of(std::size_t k) const {
    const auto& w = network.wells[k];
    return {w.centre, w.radius, dx, ring_well<Scalar>::rings_for(w.radius, dx, ring_extent)};
  }

  /// The far-field stress tensor, Pa, tension positive: diag(-sigma_x, -sigma_y).
  [[nodiscard]] tensor_t<Scalar, 2> far_field() const {
    tensor_t<Scalar, 2> far;
    far << -sigma_x, 0, 0, -sigma_y;
    return far;
  }
  /// The number of boundary layers build_hfnf puts outside each side.
  [[nodiscard]] int layer_count() const {
    return layers > 0 ? layers : boundary_layers(support, dx);
  }
};

/// The paper's fracture network (Sect. 6.2): a well of radius `well_radius` at the origin, two
/// hydraulic fractures along x from its wall to +-`hf_tip`, and two natural fractures of length
/// `nf_length` centred at (+-`nf_centre`, 0), inclined at `theta_deg` degrees to the x axis. m.
template <class Scalar = double>
fracture_network<Scalar> paper_fracture_network(Scalar well_radius = Scalar(0.02),
                                                Scalar hf_tip = Scalar(0.12),
                                                Scalar nf_length = Scalar(0.2),
                                                Scalar nf_centre = Scalar(0.25),
                                                Scalar theta_deg = Scalar(50)) {
  using vec = vector_t<Scalar, 2>;
  const Scalar pi = Scalar(3.14159265358979323846), th = theta_deg * pi / 180;
  fracture_network<Scalar> net;
  net.wells.push_back({vec(0, 0), well_radius});
  net.hydraulic.push_back({vec(well_radius, 0), vec(hf_tip, 0)});
  net.hydraulic.push_back({vec(-well_radius, 0), vec(-hf_tip, 0)});
  for (const Scalar side : {Scalar(1), Scalar(-1)}) {
    const vec c(side * nf_centre, 0), d(std::cos(th), std::sin(th));
    net.natural.push_back({c - Scalar(0.5) * nf_length * d, c + Scalar(0.5) * nf_length * d});
  }
  return net;
}

/// The Kirsch field on the boundary particles of a stress layer, linear in the wall pressure:
/// sigma_g(p) = at_zero_g + p * per_pascal_g (Pa, tension positive). Empty when the model holds
/// the far field.
template <class Scalar = double>
struct hfnf_kirsch_layer {
  std::vector<tensor_t<Scalar, 2>> at_zero, per_pascal;

  [[nodiscard]] bool active() const { return !at_zero.empty(); }
  /// Sets the layer's per-particle stress to the field at wall pressure p (Pa).
  void apply(stress_layer<2, Scalar>& layer, Scalar p) const {
    layer.sigma_particle.resize(at_zero.size());
    for (std::size_t k = 0; k < at_zero.size(); ++k)
      layer.sigma_particle[k] = at_zero[k] + p * per_pascal[k];
  }
};

/// A built HF-NF model: what a stepper and the characteristic-load analysis need.
template <class Scalar = double>
struct hfnf_scene {
  particle_set<2, Scalar> particles;    ///< real particles, then the boundary layer's
  stress_layer<2, Scalar> boundary;     ///< the confining layer: the stepper's boundary policy
  fracture_network<Scalar> network;     ///< the model's network (for analyse_interaction)
  domain_marks marks;                   ///< what the domain search marked, per real particle
  std::vector<vector_t<Scalar, 2>> x0;  ///< set-up positions of the real particles, m
  Scalar dx = 0;                        ///< the lattice spacing, m
  int layers = 0;                       ///< boundary layers outside each side
  /// hfnf_boundary_stress::kirsch: the layer's field as a function of p_l (already applied to
  /// `boundary` at p_l = 0); empty otherwise.
  hfnf_kirsch_layer<Scalar> boundary_kirsch;
};

/// Builds the HF-NF model `m`: the lattice plate (make_block), with the rings of each ring well
/// (well_layout::rings: add_ring_well, the lattice's sites in the ring region left out), the
/// domain-search marks of the network (mark_domain: wells and hydraulic fractures water, natural
/// fractures damaged; a ring well marks exactly its water rings, r < a), the
/// confining stress layer on all sides (add_stress_layer with m.layer_count() layers, holding
/// m.far_field(), ramped over m.ramp_steps; boundary densities rho0) and the initial stress of
/// the real particles through `eos` (set_uniform_stress or set_stress_field with kirsch_field;
/// `eos` is unused for hfnf_initial_stress::none); with hfnf_boundary_stress::kirsch the layer
/// holds the Kirsch field at p_l = 0 and `boundary_kirsch` its dependence on p_l. Throws
/// std::invalid_argument naming the field for a bad description (and whatever the scene functions
/// throw, e.g. a fracture outside the plate).
template <class Scalar, class Eos>
hfnf_scene<Scalar> build_hfnf(const hfnf_model<Scalar>& m, const Eos& eos) {
  using vec = vector_t<Scalar, 2>;
  if (!(m.search_radius_dx > 0) || !std::isfinite(m.search_radius_dx))
    throw std::invalid_argument("build_hfnf: 'search_radius_dx' must be finite and > 0");
  if (!(m.point_spacing_dx > 0 && m.point_spacing_dx < 1))
    throw std::invalid_argument("build_hfnf: 'point_spacing_dx' must lie in (0, 1)");
  if (!std::isfinite(m.sigma_x) || !std::isfinite(m.sigma_y))
    throw std::invalid_argument("build_hfnf: 'sigma_x' and 'sigma_y' must be finite Pa");
  if (m.layers < 0) throw std::invalid_argument("build_hfnf: 'layers' must be >= 0 (0: support)");
  if (m.initial == hfnf_initial_stress::kirsch && m.network.wells.size() != 1)
    throw std::invalid_argument(
        "build_hfnf: 'initial' = kirsch needs exactly one well in 'network', it has " +
        std::to_string(m.network.wells.size()));
  if (m.initial != hfnf_initial_stress::none && !(m.poisson > -1 && m.poisson < Scalar(0.5)))
    throw std::invalid_argument("build_hfnf: 'poisson' must lie in (-1, 0.5)");
  if (!m.well_layouts.empty() && m.well_layouts.size() != m.network.wells.size())
    throw std::invalid_argument(
        "build_hfnf: 'well_layouts' must be empty or have one entry per "
        "well (" +
        std::to_string(m.network.wells.size()) + "), it has " +
        std::to_string(m.well_layouts.size()));
  if (m.boundary_stress == hfnf_boundary_stress::kirsch && m.network.wells.size() != 1)
    throw std::invalid_argument(
        "build_hfnf: 'boundary_stress' = kirsch needs exactly one well in 'network', it has " +
        std::to_string(m.network.wells.size()));
  if (m.boundary_stress == hfnf_boundary_stress::kirsch &&
      !(m.poisson > -1 && m.poisson < Scalar(0.5)))
    throw std::invalid_argument("build_hfnf: 'poisson' must lie in (-1, 0.5)");
  const Scalar dx = m.dx;
  // Ring wells: the lattice leaves out its sites in each ring region (make_block's holes).
  std::vector<circular_hole<2, Scalar>> ring_regions;
  for (std::size_t k = 0; k < m.network.wells.size(); ++k)
    if (m.layout_of(k) == well_layout::rings) {
      if (!(m.ring_extent >= 1) || !std::isfinite(m.ring_extent))
        throw std::invalid_argument("build_hfnf: 'ring_extent' must be finite and >= 1");
      if (!(dx > 0) || !std::isfinite(dx))
        throw std::invalid_argument("build_hfnf: 'dx' must be finite and > 0 m");
      const auto rw = m.rings_of(k);
      rw.validate();
      ring_regions.push_back({rw.centre, rw.outer()});
    }
  for (std::size_t i = 0; i < ring_regions.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if ((ring_regions[i].centre - ring_regions[j].centre).norm() <
          ring_regions[i].radius + ring_regions[j].radius)
        throw std::invalid_argument("build_hfnf: the ring regions of two ring wells overlap");
  auto blk = make_block<2, Scalar>(m.plate, dx, m.density, ring_regions);
  const int layers = m.layer_count();  // after make_block has checked dx
  for (std::size_t k = 0; k < m.network.wells.size(); ++k)
    if (m.layout_of(k) == well_layout::rings)
      add_ring_well(blk.particles, m.rings_of(k), m.density);
  hfnf_scene<Scalar> out;
  out.network = m.network;
  // The domain search marks the particles within the search radius of a well's circle as water;
  // for a ring well it marks exactly the water rings (r < a): its circle is searched at
  // a - (search radius + dx/20), so that the search reaches r = a - dx/20, below the first solid
  // ring (a + dx/2) and above the outermost water ring (a - dx/2).
  fracture_network<Scalar> searched = m.network;
  const Scalar d = m.search_radius_dx * dx;
  for (std::size_t k = 0; k < searched.wells.size(); ++k)
    if (m.layout_of(k) == well_layout::rings)
      searched.wells[k].radius = std::max(searched.wells[k].radius - d - dx / 20, dx / 100);
  out.marks = mark_domain(blk.particles, searched, d, m.point_spacing_dx * dx);
  for (std::size_t k = 0; k < searched.wells.size(); ++k) {
    if (m.layout_of(k) != well_layout::rings) continue;
    const auto& w = m.network.wells[k];
    for (std::size_t i = 0; i < blk.particles.n_real; ++i) {
      const bool inside = (blk.particles.x[i] - w.centre).norm() < w.radius;
      const bool marked =
          out.marks.kind[i] == mark_kind::well && out.marks.index[i] == std::int32_t(k);
      if (inside && !marked) {  // a small well (a < search radius + dx/2): the rest of it
        out.marks.kind[i] = mark_kind::well;
        out.marks.index[i] = std::int32_t(k);
        blk.particles.state[i] = static_cast<std::uint8_t>(particle_state::water);
      }
    }
  }
  out.x0.assign(blk.particles.x.begin(),
                blk.particles.x.begin() + std::ptrdiff_t(blk.particles.n_real));
  const tensor_t<Scalar, 2> far = m.far_field();
  out.boundary = add_stress_layer(blk, all_sides, layers, far, m.ramp_steps);
  if (m.boundary_stress == hfnf_boundary_stress::kirsch) {
    const auto& w = out.network.wells[0];
    const kirsch_field<Scalar> f0{vec(w.centre), w.radius, far, m.poisson};
    const kirsch_field<Scalar> f1{vec(w.centre), w.radius, tensor_t<Scalar, 2>::Zero(), m.poisson,
                                  Scalar(1)};
    auto& kl = out.boundary_kirsch;
    for (std::size_t g = blk.particles.n_real; g < blk.particles.size(); ++g) {
      kl.at_zero.push_back(f0(blk.particles.x[g]).first);
      kl.per_pascal.push_back(f1(blk.particles.x[g]).first);
    }
    kl.apply(out.boundary, Scalar(0));
  }
  if (m.initial == hfnf_initial_stress::kirsch) {
    const auto& w = out.network.wells[0];
    set_stress_field(blk.particles, eos,
                     kirsch_field<Scalar>{vec(w.centre), w.radius, far, m.poisson});
  } else if (m.initial == hfnf_initial_stress::uniform) {
    set_uniform_stress(blk.particles, eos, far, -m.poisson * (m.sigma_x + m.sigma_y));
  }
  out.particles = std::move(blk.particles);
  out.dx = dx;
  out.layers = layers;
  return out;
}

}  // namespace iksph::scene
