// Configuration bundles: named policy aliases composed into a stepper, and their checks.
#pragma once

#include <concepts>
#include <tuple>
#include <type_traits>

#include "iksph/base/pair_term.hpp"
#include "iksph/base/particles.hpp"
#include "iksph/boundary/concept.hpp"
#include "iksph/contact/concept.hpp"
#include "iksph/correction/concept.hpp"
#include "iksph/eos/concept.hpp"
#include "iksph/fracture/concept.hpp"
#include "iksph/hourglass/concept.hpp"
#include "iksph/integrate/concept.hpp"
#include "iksph/interaction/pair_rule.hpp"
#include "iksph/kernel/concept.hpp"
#include "iksph/loading/concept.hpp"
#include "iksph/loading/discrimination.hpp"
#include "iksph/momentum/forms.hpp"
#include "iksph/search/concept.hpp"
#include "iksph/stabilisation/concept.hpp"
#include "iksph/stress/concept.hpp"
#include "iksph/viscosity/concept.hpp"

namespace iksph {

/// Config::pair_terms (a std::tuple of user pair terms, base/pair_term.hpp) when the Config
/// names one, else std::tuple<>.
template <class C>
struct pair_terms_of {
  using type = std::tuple<>;
};
template <class C>
  requires requires { typename C::pair_terms; }
struct pair_terms_of<C> {
  using type = typename C::pair_terms;
};
template <class C>
using pair_terms_t = typename pair_terms_of<C>::type;

/// A configuration is a struct of named aliases (see presets/elastic_solid.hpp):
///   scalar_type, dimension, kernel, eos, stress_model, viscosity,
///   artificial_stress, correction, hourglass, fracture, pair_rule, fluid_loading,
///   neighbour_search, integrator, boundary; optionally momentum (symmetric_momentum when
///   absent, momentum/forms.hpp), discrimination (flood_discrimination when absent,
///   loading/discrimination.hpp), contact (no_contact when absent: failed particles are frozen
///   ghosts; contact/coulomb.hpp) and pair_terms (a std::tuple of the Config's own pair terms,
///   base/pair_term.hpp; none when absent). The presets name every slot.
/// Derive from a preset and override one slot:
///   struct mine : presets::elastic_solid<2> { using kernel = wendland_c2<2>; };
/// `check_config<C>()` states each requirement with a message naming the
/// concept and its header, so a wrong slot fails with a readable error.
template <class C>
consteval bool check_config() {
  using S = typename C::scalar_type;
  constexpr int D = C::dimension;
  static_assert(D == 2 || D == 3, "Config::dimension must be 2 or 3");
  static_assert(Kernel<typename C::kernel>,
                "Config::kernel must model iksph::Kernel (iksph/kernel/concept.hpp)");
  static_assert(C::kernel::dimension == D, "Config::kernel must have the Config's dimension");
  static_assert(EquationOfState<typename C::eos>,
                "Config::eos must model iksph::EquationOfState (iksph/eos/concept.hpp)");
  static_assert(StressModel<typename C::stress_model>,
                "Config::stress_model must model iksph::StressModel (iksph/stress/concept.hpp)");
  static_assert(C::stress_model::dimension == D,
                "Config::stress_model must have the Config's dimension");
  static_assert(
      ArtificialViscosity<typename C::viscosity>,
      "Config::viscosity must model iksph::ArtificialViscosity (iksph/viscosity/concept.hpp)");
  static_assert(ArtificialStress<typename C::artificial_stress>,
                "Config::artificial_stress must model iksph::ArtificialStress "
                "(iksph/stabilisation/concept.hpp)");
  static_assert(
      GradientCorrection<typename C::correction>,
      "Config::correction must model iksph::GradientCorrection (iksph/correction/concept.hpp)");
  static_assert(
      HourglassControl<typename C::hourglass>,
      "Config::hourglass must model iksph::HourglassControl (iksph/hourglass/concept.hpp)");
  static_assert(
      NeighbourSearch<typename C::neighbour_search, S, D>,
      "Config::neighbour_search must model iksph::NeighbourSearch (iksph/search/concept.hpp)");
  static_assert(
      TimeIntegrator<typename C::integrator>,
      "Config::integrator must model iksph::TimeIntegrator (iksph/integrate/concept.hpp)");
  static_assert(Boundary<typename C::boundary, particle_set<D, S>>,
                "Config::boundary must model iksph::Boundary (iksph/boundary/concept.hpp)");
  static_assert(
      FractureCriterion<typename C::fracture>,
      "Config::fracture must model iksph::FractureCriterion (iksph/fracture/concept.hpp)");
  static_assert(std::default_initializable<typename C::fracture>,
                "Config::fracture must be default constructible (stepper<Config>::policies "
                "default-initialises it)");
  static_assert(FailedNeighbourRule<typename C::pair_rule>,
                "Config::pair_rule (the failed-neighbour slot) must model "
                "iksph::FailedNeighbourRule (iksph/interaction/pair_rule.hpp)");
  static_assert(FluidLoading<typename C::fluid_loading>,
                "Config::fluid_loading must model iksph::FluidLoading (iksph/loading/concept.hpp)");
  static_assert(std::is_same_v<typename C::fluid_loading::scalar_type, S>,
                "Config::fluid_loading must have the Config's scalar_type");
  static_assert(
      Discrimination<discrimination_t<C>>,
      "Config::discrimination must model iksph::Discrimination (iksph/loading/discrimination.hpp)");
  static_assert(ContactModel<contact_t<C>>,
                "Config::contact must model iksph::ContactModel (iksph/contact/concept.hpp)");
  static_assert(contact_t<C>::dimension == D, "Config::contact must have the Config's dimension");
  static_assert(MomentumForm<momentum_form_t<C>>,
                "Config::momentum must model iksph::MomentumForm (iksph/momentum/forms.hpp)");
  static_assert(
      !(momentum_form_t<C>::difference && (C::fracture::enabled || C::fluid_loading::enabled)),
      "Config::momentum = difference_momentum is supported only without fracture and "
      "fluid loading (momentum/forms.hpp)");
  static_assert([]<class... T>(std::tuple<T...>*) { return (PairTerm<T> && ...); }(
                    static_cast<pair_terms_t<C>*>(nullptr)),
                "Config::pair_terms must be a std::tuple of types modelling iksph::PairTerm "
                "(iksph/base/pair_term.hpp)");
  return true;
}

}  // namespace iksph
