// Maps a scene's [method] choices to one of the pre-built configurations.
#include "config.hpp"

#ifndef IKSPH_APP_ALL_CONFIGURATIONS
#define IKSPH_APP_ALL_CONFIGURATIONS 1
#endif

namespace iksph_app {
namespace {

template <class Kernel, class Criterion>
run_outcome with_rule(const scene_spec& s, const run_options& o) {
  if (s.pair_rule == pair_rule_choice::paper)
    return run_scene<app_config<Kernel, Criterion, iksph::paper_pair_rule<>>>(s, o);
  if (s.pair_rule == pair_rule_choice::moving)
    return run_scene<app_config<Kernel, Criterion, iksph::extrapolated_pair_rule<double, true>>>(s,
                                                                                                 o);
  return run_scene<app_config<Kernel, Criterion, iksph::shielded_pair_rule<>>>(s, o);
}

template <class Kernel>
run_outcome with_criterion(const scene_spec& s, const run_options& o) {
  if (s.criterion == criterion_choice::mohr_coulomb)
    return with_rule<Kernel, iksph::mohr_coulomb<>>(s, o);
  return with_rule<Kernel, iksph::rankine<>>(s, o);
}

}  // namespace

run_outcome dispatch(const scene_spec& s, const run_options& o) {
#if IKSPH_APP_ALL_CONFIGURATIONS
  if (s.kernel == kernel_choice::cubic_spline) return with_criterion<iksph::cubic_spline<2>>(s, o);
  return with_criterion<iksph::wendland_c2<2>>(s, o);
#else
  if (s.kernel != kernel_choice::cubic_spline || s.criterion != criterion_choice::mohr_coulomb ||
      s.pair_rule != pair_rule_choice::paper)
    throw scene_error(
        s.file.string() +
        ": field 'method': this iksph was built with "
        "IKSPH_APP_ALL_CONFIGURATIONS=OFF and runs only kernel = \"cubic_spline\", "
        "criterion = \"mohr_coulomb\", pair_rule = \"paper\"; allowed: that "
        "configuration (rebuild with -DIKSPH_APP_ALL_CONFIGURATIONS=ON for the others)");
  return run_scene<
      app_config<iksph::cubic_spline<2>, iksph::mohr_coulomb<>, iksph::paper_pair_rule<>>>(s, o);
#endif
}

}  // namespace iksph_app
