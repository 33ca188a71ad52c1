// Test helper: expect a std::invalid_argument whose message names a field.
#pragma once

#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

namespace iksph::testing {

/// Expects `f()` to throw std::invalid_argument whose message contains `field`.
template <class F>
void require_throws_naming(F&& f, const std::string& field) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    INFO("message: " << e.what());
    CHECK(std::string(e.what()).find(field) != std::string::npos);
    return;
  }
  FAIL_CHECK("no std::invalid_argument thrown (expected one naming '" << field << "')");
}

}  // namespace iksph::testing
