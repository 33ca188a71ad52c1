// expect: Config::correction must model iksph::GradientCorrection
// Must not compile: a gradient correction whose correction_matrix returns a scalar (det M)
// instead of the matrix B. (A wrong *parameter* type would not be caught by the concept: Eigen's
// implicit converting constructors make any matrix argument look acceptable, and the error
// surfaces later inside Eigen; see the report of tests/failtest.)
#include <cstddef>

#include "iksph/core/stepper.hpp"
#include "iksph/presets/elastic_solid.hpp"

namespace {
struct correction_wrong_signature {
  using scalar_type = double;
  static constexpr int dimension = 2;
  static constexpr bool enabled = true;
  [[nodiscard]] double correction_matrix(const iksph::tensor_t<double, 2>& m) const {
    return m.determinant();
  }
};
struct config : iksph::presets::elastic_solid<2> {
  using correction = correction_wrong_signature;
};
}  // namespace

std::size_t iksph_failtest_instantiate() { return sizeof(iksph::stepper<config>); }
