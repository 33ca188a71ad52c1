// iksph: run or check a TOML scene of the 2P-IKSPH library (docs/scene-format.md).
//   iksph run scenes/paper/B2.toml --resolution 60
//   iksph check scenes/paper/*.toml
//   iksph resume results/B2_res60
//   iksph sweep scenes/sweeps/crossing_map.toml --jobs 2
// Exit status: 0 success, 1 a scene (or option) error, 2 a run failure (a sweep: one or more
// cases failed), 3 the run diverged.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <toml++/toml.h>

#include "iksph/version.hpp"

#include "config.hpp"
#include "output.hpp"
#include "resume.hpp"
#include "scene.hpp"
#include "sweep.hpp"
#include "sweep_detail.hpp"

namespace {

using namespace iksph_app;

std::string load_text(const char* name,
                      const std::optional<iksph::characteristic_load<double>>& l) {
  char b[96];
  if (l)
    std::snprintf(b, sizeof b, "%s %.3f MPa (step %zu)", name, l->pressure / 1e6, l->step);
  else
    std::snprintf(b, sizeof b, "%s not reached", name);
  return b;
}

/// The loading in a few words: "200 Pa/step", or "pump 0.004 m^2/s" under volume control.
std::string loading_text(const scene_spec& s) {
  char b[96];
  if (s.control == control_choice::volume)
    std::snprintf(b, sizeof b, "pump %.4g m^2/s", s.injection_rate);
  else
    std::snprintf(b, sizeof b, "%.4g %s", s.rate, to_string(s.rate_unit));
  return b;
}

/// Reads a scene; `resolution` (particles along x) replaces the file's unless it is nullopt.
scene_spec load(const std::filesystem::path& file, std::optional<int> resolution) {
  scene_spec s = read_scene(file);
  if (resolution) apply_resolution(s, *resolution);
  return s;
}

int check(const std::vector<std::string>& files, std::optional<int> resolution) {
  int failed = 0;
  for (const auto& f : files) {
    try {
      const scene_spec s = load(f, resolution);
      run_options o;
      o.check_only = true;
      const run_outcome r = dispatch(s, o);
      if (const std::string w = criterion_length_warning(s); !w.empty())
        std::fprintf(stderr, "iksph check: %s\n", w.c_str());
      if (const std::string w = storage_lag_warning(s); !w.empty())
        std::fprintf(stderr, "iksph check: %s\n", w.c_str());
      std::printf(
          "%s: ok (%s: %d x %d particles = %zu + %zu boundary, dx %.4g m, %zu wells, %zu "
          "fractures, %s, %s, %s rule%s, %s)\n",
          f.c_str(), s.name.c_str(), s.resolution,
          static_cast<int>(std::lround(s.height() / s.dx())), r.summary.particles,
          r.summary.boundary_particles, s.dx(), s.wells.size(), s.fractures.size(),
          to_string(s.kernel), to_string(s.criterion), to_string(s.pair_rule),
          s.contact == contact_choice::none
              ? ""
              : (std::string(" with ") + to_string(s.contact) + " contact").c_str(),
          loading_text(s).c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "iksph check: %s\n", e.what());
      ++failed;
    }
  }
  return failed ? 1 : 0;
}

int run(const std::string& file, std::optional<int> resolution, const std::string& output,
        bool quiet, bool resume = false) {
  const char* cmd = resume ? "iksph resume" : "iksph run";
  scene_spec s;
  try {
    s = load(file, resolution);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", cmd, e.what());
    return 1;
  }
  run_options o;
  o.quiet = quiet;
  o.resume = resume;
  if (!output.empty())
    o.output = output;
  else if (!s.directory.empty())
    o.output = s.directory;
  else if (s.resolution != s.file_resolution)
    o.output = std::filesystem::path("results") / (s.name + "_res" + std::to_string(s.resolution));
  else
    o.output = std::filesystem::path("results") / s.name;
  try {
    const run_outcome r = dispatch(s, o);
    const auto& m = r.summary;
    const double ps = double(m.particles) * double(m.steps);
    std::printf(
        "%s: %zu steps, %zu particles, %s wall (%.1f s, CPU %.1f s), %.0f ns/particle-step on "
        "%d thread%s; %s, %s, %s; stop: %s; results in %s\n",
        s.name.c_str(), m.steps, m.particles, format_duration(m.seconds).c_str(), m.seconds,
        m.cpu_seconds, ps > 0 ? 1e9 * m.seconds / ps : 0.0, m.threads, m.threads == 1 ? "" : "s",
        load_text("HF initiation", m.report.hf_initiation).c_str(),
        load_text("approaching", m.report.approaching).c_str(),
        load_text("NF initiation", m.report.nf_initiation).c_str(), m.stop_reason.c_str(),
        r.directory.string().c_str());
    if (resume)
      std::printf("%s: resumed %s\n", s.name.c_str(),
                  r.resumed_from
                      ? ("from the checkpoint at step " + std::to_string(*r.resumed_from)).c_str()
                      : "from the start (no checkpoint yet)");
    if (r.diverged) {
      std::fprintf(stderr, "%s: %s: the run diverged (non-finite kinetic energy) at step %zu\n",
                   cmd, file.c_str(), m.steps);
      return 3;
    }
    return 0;
  } catch (const scene_error& e) {
    std::fprintf(stderr, "%s: %s\n", cmd, e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s: %s\n", cmd, file.c_str(), e.what());
    return 2;
  }
}

/// Continues the run in `dir` from its last checkpoint (app/resume.hpp): the scene and resolution
/// it was started with (resume.toml), refused when the scene file has changed since.
int resume(const std::filesystem::path& dir, bool quiet) {
  namespace fs = std::filesystem;
  std::string scene_file;
  std::optional<int> resolution;
  try {
    const fs::path record = dir / resume_files::record;
    if (!fs::exists(record))
      throw scene_error(dir.string() + ": no " + resume_files::record +
                        " (not the results folder of an iksph run)");
    const toml::table t = toml::parse_file(record.string());
    const auto file = t["scene"].value<std::string>();
    const auto res = t["resolution"].value<std::int64_t>();
    if (!file || !res)
      throw scene_error(record.string() +
                        ": fields 'scene' (a path) and 'resolution' (an "
                        "integer) are required");
    scene_file = *file;
    resolution = static_cast<int>(*res);
    if (!fs::exists(dir / resume_files::current) && !fs::exists(dir / resume_files::previous) &&
        fs::exists(dir / files::summary)) {
      std::printf("%s: the run is complete (%s); nothing to resume\n", dir.string().c_str(),
                  files::summary);
      return 0;
    }
    const auto read = [](const fs::path& p) {
      std::ifstream in(p, std::ios::binary);
      if (!in) throw scene_error("cannot read '" + p.string() + "'");
      return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    if (read(scene_file) != read(dir / "scene.toml"))
      throw scene_error("the scene '" + scene_file + "' has changed since the run in " +
                        dir.string() + " started (its copy: " + (dir / "scene.toml").string() +
                        "); start a new run instead");
  } catch (const toml::parse_error& e) {
    std::fprintf(stderr, "iksph resume: %s: %s\n", (dir / resume_files::record).string().c_str(),
                 std::string(e.description()).c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "iksph resume: %s\n", e.what());
    return 1;
  }
  return run(scene_file, resolution, dir.string(), quiet, true);
}

/// Runs a sweep file's cases (app/sweep.hpp); the command line's values replace the file's.
int sweep(const std::string& file, std::optional<int> jobs, std::optional<int> resolution,
          const std::string& output, bool plots, bool check_only, const char* argv0) {
  namespace fs = std::filesystem;
  sweep_spec spec;
  try {
    spec = read_sweep(file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "iksph sweep: %s\n", e.what());
    return 1;
  }
  if (jobs) spec.jobs = *jobs;
  if (resolution && spec.resolution_axis()) {
    std::fprintf(stderr,
                 "iksph sweep: %s varies the resolution: --resolution is not allowed with it\n",
                 file.c_str());
    return 1;
  }
  if (resolution) spec.resolution = *resolution;
  if (!output.empty()) spec.directory = output;
  if (check_only) {  // `iksph check` of every case's scene, written to a temporary folder
    std::string tmpl = (fs::temp_directory_path() / "iksph-sweep-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) {
      std::fprintf(stderr, "iksph sweep: cannot create a temporary folder in %s\n",
                   fs::temp_directory_path().string().c_str());
      return 2;
    }
    const auto cases = sweep_detail::make_cases(spec);
    std::printf("iksph sweep %s: checking %zu cases of %s\n", spec.name.c_str(), cases.size(),
                spec.base.string().c_str());
    int rc = 0;
    for (const auto& c : cases) {
      const std::string f = (fs::path(tmpl) / (c.name + ".toml")).string();
      std::ofstream(f, std::ios::binary) << c.scene_text;
      rc = std::max(rc, check({f}, c.resolution));
    }
    fs::remove_all(tmpl);
    return rc;
  }
  sweep_options o;
  o.plots = plots;
  std::error_code ec;
  o.executable = fs::read_symlink("/proc/self/exe", ec);  // the binary running now
  if (ec) o.executable = fs::absolute(argv0);
  try {
    return run_sweep(spec, o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "iksph sweep: %s: %s\n", file.c_str(), e.what());
    return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"iksph " IKSPH_VERSION_STRING
               ": 2P-IKSPH hydraulic fracturing runs from TOML scenes (docs/scene-format.md)"};
  app.set_version_flag("--version", std::string("iksph ") + IKSPH_VERSION_STRING);
  app.require_subcommand(1);

  int resolution = 0;
  std::string scene_file, output;
  bool quiet = false;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a scene; write VTU/PVD, CSV and JSON results");
  run_cmd->add_option("scene", scene_file, "Scene file (TOML)")->required();
  run_cmd->add_option("--resolution,-r", resolution,
                      "Particles along x instead of the scene's (keeps the physical loading rate)");
  run_cmd->add_option("--output,-o", output,
                      "Results folder (default: output.directory, else results/<name>)");
  run_cmd->add_flag("--quiet,-q", quiet, "No progress bar");

  std::vector<std::string> check_files;
  int check_resolution = 0;
  CLI::App* check_cmd =
      app.add_subcommand("check", "Validate scenes (and build their particles) without running");
  check_cmd->add_option("scenes", check_files, "Scene files (TOML)")->required();
  check_cmd->add_option("--resolution,-r", check_resolution,
                        "Check at this many particles along x");

  std::string resume_dir;
  bool resume_quiet = false;
  CLI::App* resume_cmd =
      app.add_subcommand("resume", "Continue a run from the last checkpoint in its results folder");
  resume_cmd->add_option("directory", resume_dir, "Results folder of the run")->required();
  resume_cmd->add_flag("--quiet,-q", resume_quiet, "No progress bar");

  std::string sweep_file, sweep_output;
  int sweep_jobs = 1, sweep_resolution = 0;
  bool no_plots = false, sweep_check = false;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "Run a base scene over a grid of field values; write sweep.csv and the charts");
  sweep_cmd->add_option("sweep_file", sweep_file, "Sweep file (TOML, docs/sweeps.md)")->required();
  sweep_cmd
      ->add_option("--jobs,-j", sweep_jobs, "Cases run at a time (default: sweep.jobs, else 1)")
      ->check(CLI::Range(1, 256));
  sweep_cmd
      ->add_option("--resolution,-r", sweep_resolution,
                   "Particles along x for every case instead of sweep.resolution")
      ->check(CLI::Range(4, 4000));
  sweep_cmd->add_option("--output,-o", sweep_output,
                        "Results folder (default: sweep.directory, else results/<name>)");
  sweep_cmd->add_flag("--no-plots", no_plots, "Write sweep.csv only (no charts)");
  sweep_cmd->add_flag("--check", sweep_check,
                      "Check every case's scene (as `iksph check`) without running or writing");

  CLI11_PARSE(app, argc, argv);
  auto given = [](const CLI::App* cmd, int value) {
    return cmd->count("--resolution") ? std::optional<int>(value) : std::nullopt;
  };
  if (*run_cmd) return run(scene_file, given(run_cmd, resolution), output, quiet);
  if (*resume_cmd) return resume(resume_dir, resume_quiet);
  if (*sweep_cmd)
    return sweep(sweep_file,
                 sweep_cmd->count("--jobs") ? std::optional<int>(sweep_jobs) : std::nullopt,
                 given(sweep_cmd, sweep_resolution), sweep_output, !no_plots, sweep_check, argv[0]);
  return check(check_files, given(check_cmd, check_resolution));
}
