// Library version: the single source of truth, also read by CMakeLists.txt.
#pragma once

// CMakeLists.txt parses the three lines below with a regex: keep the form
// "#define IKSPH_VERSION_<PART> <integer>".
#define IKSPH_VERSION_MAJOR 0
#define IKSPH_VERSION_MINOR 2
#define IKSPH_VERSION_PATCH 0

/// Version as one integer, MAJOR * 10000 + MINOR * 100 + PATCH, for `#if`.
#define IKSPH_VERSION \
  (IKSPH_VERSION_MAJOR * 10000 + IKSPH_VERSION_MINOR * 100 + IKSPH_VERSION_PATCH)

#define IKSPH_DETAIL_STR_IMPL(x) #x
#define IKSPH_DETAIL_STR(x) IKSPH_DETAIL_STR_IMPL(x)

/// Version as the string literal "MAJOR.MINOR.PATCH".
#define IKSPH_VERSION_STRING            \
  IKSPH_DETAIL_STR(IKSPH_VERSION_MAJOR) \
  "." IKSPH_DETAIL_STR(IKSPH_VERSION_MINOR) "." IKSPH_DETAIL_STR(IKSPH_VERSION_PATCH)

namespace iksph {

/// Version as "MAJOR.MINOR.PATCH", e.g. "0.1.0".
inline constexpr const char* version_string = IKSPH_VERSION_STRING;

}  // namespace iksph
