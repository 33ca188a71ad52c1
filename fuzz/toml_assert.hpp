// Force-included (-include) into every translation unit of the fuzz and replay builds, before
// toml++: turns toml++'s internal assertions (TOML_ASSERT, and TOML_ASSERT_ASSUME without
// NDEBUG) into a call of iksph_fuzz::toml_assert_failed (fuzz_scene.cpp). That function lets the
// fuzzer go on past toml++ 3.3's parser assertions (fuzz/README.md, finding 1: parser
// preconditions broken by malformed TOML such as "[`a]" or "e=[}"; upstream
// marzer/tomlplusplus#301) by recording them and throwing iksph_fuzz::tomlpp_parser_assertion,
// and aborts on any other failed assertion (a new finding). Must not be used with NDEBUG: toml++
// then ignores TOML_ASSERT and turns TOML_ASSERT_ASSUME into __builtin_assume.
#pragma once

#ifdef NDEBUG
#error "fuzz/toml_assert.hpp needs assertions: do not define NDEBUG in the fuzz/replay builds"
#endif

namespace iksph_fuzz {
/// Handles a failed toml++ assertion: throws tomlpp_parser_assertion or aborts.
[[noreturn]] void toml_assert_failed(const char* expr, const char* file, int line);
}  // namespace iksph_fuzz

#define TOML_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::iksph_fuzz::toml_assert_failed(#expr, __FILE__, __LINE__))
