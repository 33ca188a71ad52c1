// libFuzzer target over the app's scene parser and validator (issue #6): read_scene (toml++
// parse, every field check, validate_geometry) and apply_resolution on what it accepts.
//
// Expected outcome of an input: a valid scene, or an iksph_app::scene_error. A finding is
// anything else: a crash, an ASan/UBSan report, an exception of another type, a timeout, a leak,
// or an accepted scene that breaks a documented invariant (check_invariants below: a scene that
// read_scene or apply_resolution accepted must have finite values, a domain of whole particle
// spacings, wells and fractures inside the particle region, ...).
//
// read_scene takes only a file path, so each input is written to a per-process file in /dev/shm
// (or the temporary directory) first; the file's stem, "scene", is a valid default scene name.
//
// toml++'s own assertions are routed to iksph_fuzz::toml_assert_failed (fuzz/toml_assert.hpp,
// force-included): a failed parser assertion (finding 1) is recorded and tolerated, any other
// aborts. Inputs that would reach finding 2 (undefined behaviour in toml++) are skipped.
//
// Built by fuzz/run.sh (clang, -fsanitize=fuzzer,address,undefined) and, without libFuzzer, by
// fuzz/replay.cpp, which feeds files to LLVMFuzzerTestOneInput (the corpus replay test).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iterator>
#include <map>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include <unistd.h>

#include "scene.hpp"

namespace iksph_fuzz {

/// Thrown for a failed toml++ parser assertion, which the fuzzer tolerates (toml_assert.hpp).
struct tomlpp_parser_assertion : std::exception {
  [[nodiscard]] const char* what() const noexcept override {
    return "toml++ 3.3 parser assertion (a parser precondition broken by malformed TOML)";
  }
};

}  // namespace iksph_fuzz

namespace {

/// Reports a broken invariant and aborts (a finding for libFuzzer and for the replay test).
[[noreturn]] void violated(const char* what, const iksph_app::scene_spec& s) {
  std::fprintf(stderr, "fuzz_scene: INVARIANT VIOLATED on an accepted scene (resolution %d): %s\n",
               s.resolution, what);
  std::abort();
}

void require(bool ok, const char* what, const iksph_app::scene_spec& s) {
  if (!ok) violated(what, s);
}

bool finite(const iksph_app::point& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); }

/// What docs/scene-format.md promises of every scene the validator lets through. Tolerances are
/// a little looser than the validator's own (1e-12 m, 1e-9 relative) so that only real holes
/// in the validation, not rounding at its boundaries, count as findings.
void check_invariants(const iksph_app::scene_spec& s) {
  require(s.resolution >= 4 && s.resolution <= 4000, "resolution outside [4, 4000]", s);
  require(s.file_resolution >= 4 && s.file_resolution <= 4000, "file resolution outside [4, 4000]",
          s);
  require(finite(s.lower) && finite(s.upper), "non-finite domain corner", s);
  require(s.upper[0] > s.lower[0] && s.upper[1] > s.lower[1], "upper not above lower", s);
  const double w = s.width(), h = s.height(), dx = s.dx();
  require(std::isfinite(w) && std::isfinite(h) && std::isfinite(dx) && dx > 0,
          "non-finite or non-positive width, height or dx", s);
  const double cells_y = h / dx;
  require(std::round(cells_y) >= 1 && std::abs(std::round(cells_y) * dx - h) <= 1e-8 * h,
          "height is not a whole number of particle spacings", s);
  require(s.smoothing >= 1 && s.smoothing <= 2, "smoothing outside [1, 2]", s);
  const double numbers[] = {s.series_value,
                            s.density,
                            s.young,
                            s.poisson,
                            s.cohesion,
                            s.friction_angle_deg,
                            s.tensile_strength,
                            s.gruneisen,
                            s.hugoniot_b,
                            s.hugoniot_c,
                            s.shield_radius,
                            s.viscosity_alpha,
                            s.viscosity_beta,
                            s.viscosity_eta2,
                            s.artificial_stress,
                            s.damping,
                            s.cfl,
                            s.search_radius,
                            s.discrimination_radius,
                            s.skin,
                            s.sigma_x,
                            s.sigma_y,
                            s.rate,
                            s.initial_pressure,
                            s.max_pressure};
  for (double v : numbers) require(std::isfinite(v), "a non-finite number field", s);
  require(s.density > 0 && s.young > 0, "non-positive density or Young's modulus", s);
  require(s.cfl > 0 && s.cfl <= 1, "cfl outside (0, 1]", s);
  require(s.rate >= 0 && s.initial_pressure >= 0, "negative rate or initial pressure", s);
  require(s.max_pressure >= s.initial_pressure, "max_pressure below initial_pressure", s);
  require(s.max_steps >= 1 && s.history_every >= 1, "zero max_steps or history_every", s);
  require(!s.name.empty(), "empty scene name", s);
  // The particle region: lattice sites lie at lower + (k + 1/2) dx. The validator allows 1e-12 m.
  const double tol = std::max(1e-9 * (w + h), 2e-12);
  const double lo_x = s.lower[0] + 0.5 * dx - tol, hi_x = s.upper[0] - 0.5 * dx + tol;
  const double lo_y = s.lower[1] + 0.5 * dx - tol, hi_y = s.upper[1] - 0.5 * dx + tol;
  auto inside = [&](const iksph_app::point& p, double m) {
    return p[0] - m >= lo_x && p[0] + m <= hi_x && p[1] - m >= lo_y && p[1] + m <= hi_y;
  };
  for (const auto& well : s.wells) {
    require(finite(well.centre) && std::isfinite(well.radius), "non-finite well", s);
    require(well.radius >= 0.5 * dx, "well radius below dx/2", s);
    require(inside(well.centre, well.radius), "well outside the particle region", s);
  }
  for (const auto& f : s.fractures) {
    require(finite(f.from) && finite(f.to), "non-finite fracture end", s);
    require(std::hypot(f.to[0] - f.from[0], f.to[1] - f.from[1]) > 0, "zero-length fracture", s);
    require(inside(f.from, 0) && inside(f.to, 0), "fracture end outside the particle region", s);
  }
}

/// The temporary scene file of this process; its folder is removed at exit. Held by a pointer
/// that is never freed, so that the atexit handler cannot outlive it.
const std::filesystem::path& scratch_file() {
  static const std::filesystem::path* file = [] {
    std::error_code ec;
    std::filesystem::path dir = "/dev/shm";
    if (!std::filesystem::is_directory(dir, ec)) dir = std::filesystem::temp_directory_path();
    dir /= "iksph_fuzz_scene_" + std::to_string(static_cast<long>(::getpid()));
    std::filesystem::create_directories(dir);
    return new std::filesystem::path(dir / "scene.toml");
  }();
  static const bool cleanup_registered = [] {
    std::atexit([] {
      std::error_code e;
      std::filesystem::remove_all(file->parent_path(), e);
    });
    return true;
  }();
  (void)cleanup_registered;
  return *file;
}

/// Finding 2 (fuzz/README.md): toml++ 3.3 reaches __builtin_unreachable (undefined behaviour,
/// in every build) in is_non_ascii_horizontal_whitespace for a code point in U+00A1..U+0499,
/// U+2C5E..U+2FFF, U+3001..U+3057 or U+FB26..U+FEFE (the lookup's children 0, 11 and 63 have no
/// case) that it tests for whitespace: outside strings and comments, or after a line-ending
/// backslash in a multi-line basic string; upstream marzer/tomlplusplus#190, #295. UBSan cannot
/// go on past it, so inputs holding such a code point anywhere are skipped and counted: the
/// fuzzer keeps exploring everything else.
bool holds_known_unicode_bug(const std::uint8_t* data, std::size_t size) {
  auto bad = [](unsigned cp) {
    return (cp >= 0xA1 && cp <= 0x499) || (cp >= 0x2C5E && cp <= 0x2FFF) ||
           (cp >= 0x3001 && cp <= 0x3057) || (cp >= 0xFB26 && cp <= 0xFEFE);
  };
  auto cont = [&](std::size_t k) { return k < size && (data[k] & 0xC0) == 0x80; };
  for (std::size_t k = 0; k < size; ++k) {
    const unsigned b = data[k];
    if (b >= 0xC2 && b <= 0xDF && cont(k + 1)) {
      if (bad(((b & 0x1Fu) << 6) | (data[k + 1] & 0x3Fu))) return true;
    } else if (b >= 0xE0 && b <= 0xEF && cont(k + 1) && cont(k + 2)) {
      if (bad(((b & 0x0Fu) << 12) | ((data[k + 1] & 0x3Fu) << 6) | (data[k + 2] & 0x3Fu)))
        return true;
    }
  }
  return false;
}

/// Writes one input to the scratch file.
void write_file(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f || (size > 0 && std::fwrite(data, 1, size, f) != size)) {
    std::perror("fuzz_scene: cannot write the scratch scene file");
    std::abort();
  }
  std::fclose(f);
}

/// Lines of toml++ 3.3's parser.inl whose failed assertion is a known finding with a reproducer
/// in fuzz/findings/ (README.md, finding 1): 3037 parse_key's precondition (tomlpp_parse_key_*),
/// 2549 and 2636 parse_value's (tomlpp_parse_value_*), 2345 parse_time's (tomlpp_parse_time_*).
constexpr int known_parser_lines[] = {3037, 2549, 2636, 2345};

/// Failed assertions per parser.inl line, reported at exit.
std::map<int, std::pair<std::string, std::size_t>>& parser_assertions() {
  static auto* m = new std::map<int, std::pair<std::string, std::size_t>>;
  return *m;
}

}  // namespace

/// toml++'s parser asserts preconditions that some malformed documents break; without the
/// assertion it then reports a normal parse error (checked for the known ones, README.md), so a
/// failed parser.inl assertion is recorded, its first input saved (unknown lines only, to
/// $IKSPH_FUZZ_FINDINGS or the working directory) and the input rejected: the fuzzer goes on.
/// A failed assertion elsewhere in toml++ aborts (a finding).
void iksph_fuzz::toml_assert_failed(const char* expr, const char* file, int line) {
  if (!std::string_view(file).ends_with("parser.inl")) {
    std::fprintf(stderr, "fuzz_scene: toml++ assertion failed: %s (%s:%d)\n", expr, file, line);
    std::abort();
  }
  auto& m = parser_assertions();
  if (m.empty())
    std::atexit([] {
      for (const auto& [l, e] : parser_assertions())
        std::fprintf(stderr,
                     "fuzz_scene: toml++ parser.inl:%d assertion '%s' failed on %zu runs%s\n", l,
                     e.first.c_str(), e.second,
                     std::find(std::begin(known_parser_lines), std::end(known_parser_lines), l) !=
                             std::end(known_parser_lines)
                         ? " (known, finding 1)"
                         : " (NEW: input saved)");
    });
  auto [it, first] = m.try_emplace(line, expr, 0);
  ++it->second.second;
  if (first && std::find(std::begin(known_parser_lines), std::end(known_parser_lines), line) ==
                   std::end(known_parser_lines)) {
    const char* dir = std::getenv("IKSPH_FUZZ_FINDINGS");
    const std::filesystem::path to = std::filesystem::path(dir ? dir : ".") /
                                     ("tomlpp_parser_assert_line" + std::to_string(line) + ".toml");
    std::error_code ec;
    std::filesystem::copy_file(scratch_file(), to,
                               std::filesystem::copy_options::overwrite_existing, ec);
    std::fprintf(stderr, "fuzz_scene: NEW toml++ parser.inl:%d assertion '%s'; input saved to %s\n",
                 line, expr, to.c_str());
  }
  throw tomlpp_parser_assertion{};
}

namespace {

/// apply_resolution on a copy: a scene_error, or a scene that keeps the invariants.
void try_resolution(const iksph_app::scene_spec& s, int resolution) {
  iksph_app::scene_spec t = s;
  try {
    iksph_app::apply_resolution(t, resolution);
  } catch (const iksph_app::scene_error&) {
    return;
  }
  check_invariants(t);
}

}  // namespace

/// One fuzz input: a scene file's bytes.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (holds_known_unicode_bug(data, size)) {
    static std::size_t skipped = 0;
    if (skipped++ == 0)
      std::atexit([] {
        std::fprintf(stderr, "fuzz_scene: known toml++ bug (finding 2): %zu inputs skipped\n",
                     skipped);
      });
    return 0;
  }
  const std::filesystem::path& file = scratch_file();
  write_file(file, data, size);
  iksph_app::scene_spec s;
  try {
    s = iksph_app::read_scene(file);
  } catch (const iksph_app::scene_error&) {
    return 0;  // a rejected scene: the expected outcome for most inputs
  } catch (const iksph_fuzz::tomlpp_parser_assertion&) {
    return 0;  // finding 1: recorded by toml_assert_failed
  }
  // Any other exception escapes: libFuzzer reports it as a crash (uncaught exception).
  check_invariants(s);
  // --resolution: the bounds, a coarser, a finer and (from the input) an arbitrary value.
  for (int r : {3, 4001, 4, s.file_resolution / 2, 2 * s.file_resolution}) {
    if (r < 4 || r > 4000) {
      iksph_app::scene_spec t = s;
      bool rejected = false;
      try {
        iksph_app::apply_resolution(t, r);
      } catch (const iksph_app::scene_error&) {
        rejected = true;
      }
      require(rejected, "apply_resolution accepted a resolution outside [4, 4000]", s);
      continue;
    }
    try_resolution(s, r);
  }
  if (size > 0) try_resolution(s, 4 + static_cast<int>(data[size - 1]) * 15);  // 4 ... 3829
  return 0;
}
