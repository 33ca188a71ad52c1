// "Off costs nothing": empty off-policies, [[no_unique_address]] layout of stepper::policies,
// and the compile-time flags that keep disabled per-particle fields out of the stepper.
#include <cstddef>
#include <cstdio>
#include <type_traits>

#include <catch2/catch.hpp>

#include "iksph/boundary/concept.hpp"
#include "iksph/core/stepper.hpp"
#include "iksph/correction/randles_libersky.hpp"
#include "iksph/eos/mie_grueneisen.hpp"
#include "iksph/hourglass/concept.hpp"
#include "iksph/presets/elastic_solid.hpp"
#include "iksph/search/brute_force.hpp"
#include "iksph/stabilisation/gray_monaghan_swift.hpp"
#include "iksph/viscosity/monaghan.hpp"
#include "iksph/viscosity/no_viscosity.hpp"

namespace {

using base2 = iksph::presets::elastic_solid<2>;
using base3 = iksph::presets::elastic_solid<3>;

struct with_viscosity : base2 {
  using viscosity = iksph::monaghan_viscosity<double>;
};
struct stateless_search : base2 {
  using neighbour_search = iksph::brute_force<2>;
};
struct with_energy : base2 {
  using eos = iksph::mie_grueneisen<double>;
};
struct everything_on : base2 {
  using eos = iksph::mie_grueneisen<double>;
  using viscosity = iksph::monaghan_viscosity<double>;
  using artificial_stress = iksph::gray_monaghan_swift<2>;
  using correction = iksph::randles_libersky<2>;
};

/// The non-empty members of stepper<C>::policies, in the same order, without any empty policy.
template <class C>
struct only_state {
  typename C::kernel kernel;
  typename C::eos eos;
  typename C::stress_model stress;
  typename C::integrator integrator;
  typename C::neighbour_search search;
};
template <class C>
struct only_state_with_viscosity {
  typename C::kernel kernel;
  typename C::eos eos;
  typename C::stress_model stress;
  typename C::integrator integrator;
  typename C::viscosity viscosity;
  typename C::neighbour_search search;
};
/// For a stateless (empty) neighbour search: just kernel, eos, stress and integrator.
template <class C>
struct kernel_eos_stress_integrator {
  typename C::kernel kernel;
  typename C::eos eos;
  typename C::stress_model stress;
  typename C::integrator integrator;
};

template <class C>
using policies_of = typename iksph::stepper<C>::policies;

// Every off-policy is an empty class: [[no_unique_address]] can then give it no storage.
static_assert(std::is_empty_v<iksph::no_viscosity<double>>);
static_assert(std::is_empty_v<iksph::no_viscosity<float>>);
static_assert(std::is_empty_v<iksph::no_artificial_stress<2>>);
static_assert(std::is_empty_v<iksph::no_artificial_stress<3>>);
static_assert(std::is_empty_v<iksph::no_correction<2>>);
static_assert(std::is_empty_v<iksph::no_correction<3>>);
static_assert(std::is_empty_v<iksph::no_boundary>);
static_assert(std::is_empty_v<iksph::no_hourglass_control<double>>);
static_assert(std::is_empty_v<iksph::brute_force<2>>);  // the stateless search

// The all-off preset's policies hold exactly the non-empty members: the empty
// [[no_unique_address]] slots (viscosity, artificial stress, correction, hourglass control,
// boundary) add nothing.
static_assert(sizeof(policies_of<base2>) == sizeof(only_state<base2>));
static_assert(sizeof(policies_of<base3>) == sizeof(only_state<base3>));
static_assert(sizeof(policies_of<stateless_search>) ==
              sizeof(kernel_eos_stress_integrator<stateless_search>));
// Turning viscosity on costs what a plain struct with the viscosity inserted at the same place
// costs (see the test case below for the rule).
static_assert(sizeof(policies_of<with_viscosity>) ==
              sizeof(only_state_with_viscosity<with_viscosity>));

// Disabled slots are compiled out of the stepper: a pair term whose slot is off is not in the
// stepper's tuple of terms (so it owns no per-particle array and costs no call in the pair loop),
// and the engine's compile-time switches guard the remaining arrays (`has_heat`: the heating
// array, `has_b`: B, `has_energy`: the energy integration). One cost remains and is not "off":
// particle_set always stores the specific energy e (8 bytes per particle) whatever the EOS.
template <class C>
using terms_of = typename iksph::stepper<C>::terms_type;
using all_off = iksph::engine<base2>;
static_assert(std::tuple_size_v<terms_of<base2>> == 0);
static_assert(!all_off::has_energy && !all_off::has_heat && !all_off::has_b);
static_assert(!all_off::has_correction && !all_off::has_states);
static_assert(iksph::engine<with_energy>::has_energy);
static_assert(!iksph::engine<with_energy>::has_heat);  // energy, but no term heats
static_assert(std::tuple_size_v<terms_of<with_viscosity>> == 1);
static_assert(std::tuple_size_v<terms_of<everything_on>> == 2);  // artificial stress, viscosity
static_assert(iksph::engine<everything_on>::has_energy && iksph::engine<everything_on>::has_heat);
static_assert(iksph::engine<everything_on>::has_correction && iksph::engine<everything_on>::has_b);

}  // namespace

TEST_CASE("zero cost: the off policies take no space in stepper::policies", "[zero_cost]") {
  const std::size_t all_off_size = sizeof(policies_of<base2>);
  const std::size_t state = sizeof(only_state<base2>);
  std::printf(
      "policies<elastic_solid<2>>: %zu bytes; kernel %zu + eos %zu + stress %zu + "
      "integrator %zu + search %zu (+ padding) = %zu bytes\n",
      all_off_size, sizeof(base2::kernel), sizeof(base2::eos), sizeof(base2::stress_model),
      sizeof(base2::integrator), sizeof(base2::neighbour_search), state);
  CHECK(all_off_size == state);
  CHECK(sizeof(policies_of<stateless_search>) ==
        sizeof(kernel_eos_stress_integrator<stateless_search>));
  std::printf("policies with brute_force search: %zu bytes = kernel + eos + stress + integrator\n",
              sizeof(policies_of<stateless_search>));
}

TEST_CASE("zero cost: monaghan_viscosity adds its own size, modulo alignment", "[zero_cost]") {
  // Rule: with every member's size a multiple of its alignment, inserting a member V adds
  // sizeof(V) plus the change in padding before the next member and at the end. That change is
  // at most alignof(policies) - 1 either way, and the total stays a multiple of
  // alignof(policies): delta is the multiple of alignof(policies) nearest sizeof(V) from the
  // layout, exactly what the plain struct `only_state_with_viscosity` gives.
  const std::size_t v = sizeof(iksph::monaghan_viscosity<double>);
  const std::size_t a = alignof(policies_of<with_viscosity>);
  const std::ptrdiff_t delta = static_cast<std::ptrdiff_t>(sizeof(policies_of<with_viscosity>)) -
                               static_cast<std::ptrdiff_t>(sizeof(policies_of<base2>));
  std::printf(
      "monaghan_viscosity: sizeof = %zu, policies grow by %td bytes (alignof(policies) = "
      "%zu)\n",
      v, delta, a);
  CHECK(v == 3 * sizeof(double));
  CHECK(delta % static_cast<std::ptrdiff_t>(a) == 0);
  CHECK(delta > static_cast<std::ptrdiff_t>(v) - static_cast<std::ptrdiff_t>(a));
  CHECK(delta < static_cast<std::ptrdiff_t>(v) + static_cast<std::ptrdiff_t>(a));
  CHECK(sizeof(policies_of<with_viscosity>) == sizeof(only_state_with_viscosity<with_viscosity>));
  // Where every member is 8-aligned (the stateless search), the growth is exactly sizeof(V).
  struct stateless_with_viscosity : stateless_search {
    using viscosity = iksph::monaghan_viscosity<double>;
  };
  if (alignof(policies_of<stateless_with_viscosity>) == alignof(double))
    CHECK(sizeof(policies_of<stateless_with_viscosity>) - sizeof(policies_of<stateless_search>) ==
          v);
}
