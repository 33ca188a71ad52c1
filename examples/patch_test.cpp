// patch_test: the simplest validation of an SPH solid. A square (or cubic) rock block is loaded
// on every side by a layer of ghost particles carrying a confining stress (10 / 5 MPa, and 7.5 MPa
// along z in 3D, compression); after dynamic relaxation the interior must hold that uniform
// stress. It runs the same case as tests/validation/test_patch.cpp (examples/cases/patch_case.hpp).
//
//   patch_test [--dim 2|3] [--resolution N] [--help]
//
// Writes $IKSPH_RESULTS_DIR/patch_test_<D>d.csv (default folder "results"): one row with the
// measured errors, the tolerance and the run size. Exit code: 0 when the largest interior error
// is below 1% of the far field, 1 when not, 2 for a bad command line.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "iksph/boundary/stress_layer.hpp"
#include "iksph/io/csv.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "cases/args.hpp"
#include "cases/patch_case.hpp"

namespace {
// The ready-made elastic solid, confined by a stress layer instead of free surfaces.
template <int D>
struct confined : iksph::presets::elastic_solid<D> {
  using boundary = iksph::stress_layer<D>;
};

constexpr double tolerance = 0.01;  // max |sigma - sigma_far| / max |sigma_far| (issue #2)

constexpr const char* usage =
    "usage: patch_test [--dim 2|3] [--resolution N] [--help]\n"
    "  --dim D         2 (plane strain, default) or 3\n"
    "  --resolution N  particles along each side: integer in [8, 64] in 2D (default 32),\n"
    "                  [8, 24] in 3D (default 14)\n"
    "Writes patch_test_<D>d.csv into $IKSPH_RESULTS_DIR (default results).\n";

template <int D>
int run(int cells, const std::filesystem::path& dir) {
  iksph::cases::patch_parameters prm;  // the paper's rock, a 0.2 m block
  prm.cells = cells;
  const auto r = iksph::cases::run_patch<confined<D>>(prm);
  std::printf(
      "patch test %dD, %d particles per side: %zu particles (%zu interior), %zu steps, "
      "%.1f s\n",
      D, cells, r.particles, r.interior, r.steps, r.seconds);
  std::printf("  closed form: the uniform far field, diagonal (%.1f, %.1f", -prm.sx / 1e6,
              -prm.sy / 1e6);
  if (D == 3) std::printf(", %.1f", -prm.sz / 1e6);
  std::printf(") MPa (tension positive), no shear\n");
  std::printf(
      "  interior error |sigma - sigma_far| / max|sigma_far|: max %.3e, mean %.3e, "
      "tolerance %.0e\n",
      r.max_error, r.mean_error, tolerance);
  const bool pass = r.interior > 0 && r.max_error < tolerance;

  iksph::io::csv_table table({"dimension", "cells", "particles", "interior", "steps", "seconds",
                              "max_error", "mean_error", "tolerance", "pass"});
  table.add_row({double(D), double(cells), double(r.particles), double(r.interior), double(r.steps),
                 r.seconds, r.max_error, r.mean_error, tolerance, pass ? 1. : 0.});
  const auto path = dir / ("patch_test_" + std::to_string(D) + "d.csv");
  table.write(path);
  std::printf("wrote %s\npatch_test: %s (max error %.3e, tolerance %.0e)\n", path.string().c_str(),
              pass ? "PASS" : "FAIL", r.max_error, tolerance);
  return pass ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) try {
  iksph::examples::arguments args("patch_test", usage, argc, argv);
  int dim = 2, cells = 0;  // 0: the dimension's default
  while (args.next()) {
    if (args.is_help()) {
      return args.help();
    } else if (args.is("--dim")) {
      const std::string_view v = args.value();
      if (!iksph::examples::parse_number(v, dim) || (dim != 2 && dim != 3))
        return args.bad("--dim '" + std::string(v) + "' is not 2 or 3");
    } else if (args.is("--resolution")) {
      const std::string_view v = args.value();
      if (!iksph::examples::parse_number(v, cells) || cells < 1)
        return args.bad("--resolution '" + std::string(v) +
                        "' is not an integer in [8, 64] (2D) or [8, 24] (3D)");
    } else {
      return args.unknown("--dim, --resolution, --help");
    }
  }
  const int max_cells = dim == 2 ? 64 : 24;
  if (cells == 0) cells = dim == 2 ? 32 : 14;  // as the tests
  if (cells < 8 || cells > max_cells)
    return args.bad("--resolution " + std::to_string(cells) + " is outside [8, " +
                    std::to_string(max_cells) + "] for --dim " + std::to_string(dim));

  const std::filesystem::path dir = iksph::examples::results_dir();
  return dim == 2 ? run<2>(cells, dir) : run<3>(cells, dir);
} catch (const std::exception& e) {
  std::fprintf(stderr, "patch_test: error: %s\n", e.what());
  return 1;
}
