// `iksph sweep`: running the cases as processes and collecting sweep.csv (sweep.hpp).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include "iksph/io/csv.hpp"

#include "json_reader.hpp"
#include "output.hpp"
#include "resume.hpp"
#include "sweep.hpp"
#include "sweep_detail.hpp"

extern char** environ;

namespace iksph_app {
namespace {

namespace fs = std::filesystem;
using namespace sweep_detail;

constexpr const char* status_file = "case_status.toml";  ///< exit status and error of a case
constexpr const char* log_file = "run.log";              ///< the case's standard output
constexpr const char* err_file = "run.err";              ///< ... and its standard error

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The last non-empty line of a file (a failed run's error).
std::string last_line(const fs::path& p) {
  std::istringstream in(read_text(p));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string r = "\"";
  for (const char c : s) r += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return r + "\"";
}

std::string number(double v, const char* fmt = "%.6g") {
  char b[40];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

/// What one case did.
struct case_run {
  enum class action { run, resume, keep } what = action::run;
  int exit = -1;                       ///< the process' exit status (-1: not run)
  std::string error;                   ///< its last line on stderr when it failed
  std::string status;                  ///< ok, failed, diverged, killed
  double wall = 0;                     ///< s, this sweep's process (0 when kept)
  std::optional<toml::table> summary;  ///< summary.json of the run
  fs::path dir, scene;
};

std::string status_of(int exit_code) {
  return exit_code == 0     ? "ok"
         : exit_code == 3   ? "diverged"
         : exit_code >= 128 ? "killed"
                            : "failed";
}

/// Prepares a case: writes its scene (only when its text changed, so a checkpoint stays
/// resumable) and decides whether it runs, resumes or is kept as finished.
void prepare(const sweep_case& c, case_run& r) {
  fs::create_directories(r.dir);
  const bool same = read_text(r.scene) == c.scene_text;
  if (!same) iksph::io::write_file_atomic(r.scene, c.scene_text);
  const bool checkpoint =
      fs::exists(r.dir / resume_files::current) || fs::exists(r.dir / resume_files::previous);
  if (same && !checkpoint && fs::exists(r.dir / files::summary) &&
      fs::exists(r.dir / status_file)) {
    try {
      const toml::table t = toml::parse_file((r.dir / status_file).string());
      if (t["exit"].value<std::int64_t>() == 0) {
        r.what = case_run::action::keep;
        r.exit = 0;
        return;
      }
    } catch (const toml::parse_error&) {
    }
  }
  r.what = same && checkpoint && fs::exists(r.dir / resume_files::record) ? case_run::action::resume
                                                                          : case_run::action::run;
  fs::remove(r.dir / status_file);
}

std::vector<std::string> child_environment(int jobs) {
  std::vector<std::string> env;
  bool threads = false, wait = false;
  for (char** e = environ; e && *e; ++e) {
    env.emplace_back(*e);
    threads |= env.back().rfind("OMP_NUM_THREADS=", 0) == 0;
    wait |= env.back().rfind("OMP_WAIT_POLICY=", 0) == 0;
  }
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  if (!threads)
    env.push_back("OMP_NUM_THREADS=" + std::to_string(std::max(1u, hw / unsigned(jobs))));
  if (!wait) env.emplace_back("OMP_WAIT_POLICY=passive");
  return env;
}

/// Starts `argv` with stdout and stderr into files (appended on a resume). Throws on failure.
pid_t spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env,
            const fs::path& out, const fs::path& err, bool append, bool search_path = false) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const int flags = O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC);
  if (!out.empty()) posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), flags, 0644);
  if (!err.empty()) posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), flags, 0644);
  std::vector<char*> a, e;
  for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  for (const auto& s : env) e.push_back(const_cast<char*>(s.c_str()));
  e.push_back(nullptr);
  pid_t pid = 0;
  const int rc = search_path ? posix_spawnp(&pid, a[0], &fa, nullptr, a.data(), e.data())
                             : posix_spawn(&pid, a[0], &fa, nullptr, a.data(), e.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start '" + argv[0] + "': " + std::strerror(rc));
  return pid;
}

int exit_code(int wstatus) {
  if (WIFEXITED(wstatus)) return WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) return 128 + WTERMSIG(wstatus);
  return 255;
}

/// The regime of one natural fracture from its summary.json entry, most telling first:
/// crossed, activated (a crack from an NF tip), dilated (arrest with opening), arrested,
/// reached, not reached.
std::string nf_regime(const toml::table& nf) {
  if (nf["crossed"]["reached"].value_or(false)) return "crossed";
  const auto* tips = nf["activated_tips"].as_array();
  if (tips && !tips->empty()) return "activated";
  if (nf["arrested"].value_or(false) && nf["dilated"].value_or(false)) return "dilated";
  if (nf["arrested"].value_or(false)) return "arrested";
  if (nf["reached"]["reached"].value_or(false)) return "reached";
  return "not reached";
}

int rank_of(const std::string& regime) {
  static const char* order[] = {"not reached", "reached",   "arrested",
                                "dilated",     "activated", "crossed"};
  for (int i = 0; i < 6; ++i)
    if (regime == order[i]) return i;
  return -1;
}

std::string mpa(toml::node_view<const toml::node> stamp) {
  if (!stamp["reached"].value_or(false)) return "";
  const auto p = stamp["pressure_Pa"].value<double>();
  return p ? number(*p / 1e6) : "";
}

/// One line of progress for a finished case.
std::string case_line(const sweep_spec& spec, const sweep_case& c, const case_run& r) {
  std::string s = c.name + " (";
  for (std::size_t a = 0; a < spec.axes.size(); ++a)
    s += (a ? ", " : "") + spec.axes[a].fields.front() + " = " +
         value_text(*spec.axes[a].values.front().get(c.index[a]));
  s += "): ";
  if (r.what == case_run::action::keep)
    s += "finished before, kept";
  else if (r.exit == 0)
    s += std::string(r.what == case_run::action::resume ? "resumed, " : "") + "ok in " +
         format_duration(r.wall);
  else
    s += r.status + " (exit " + std::to_string(r.exit) + "): " + r.error;
  if (r.summary) {
    const toml::table& m = *r.summary;
    const std::string hf = mpa(m["characteristic_loads"]["hf_initiation"]);
    s += "; HF initiation " + (hf.empty() ? std::string("not reached") : hf + " MPa");
    if (const auto* nat = m["modes"]["natural"].as_array())
      for (std::size_t k = 0; k < nat->size(); ++k)
        if (const auto* nf = nat->get(k)->as_table())
          s += "; NF " + std::to_string(k) + " " + nf_regime(*nf);
  }
  return s;
}

void write_table(const sweep_spec& spec, const std::vector<sweep_case>& cases,
                 const std::vector<case_run>& runs, const fs::path& dir) {
  std::size_t nfs = 0;
  for (const auto& r : runs)
    if (r.summary)
      if (const auto* a = (*r.summary)["modes"]["natural"].as_array())
        nfs = std::max(nfs, a->size());
  std::ostringstream o;
  o << "case";
  for (const auto& a : spec.axes)
    for (const auto& f : a.fields) o << ',' << csv_field(f);
  o << ",status,exit,error,regime,hf_initiation_MPa,approaching_MPa,nf_initiation_MPa,"
       "balance_failures,stop_reason,steps,particles,threads,run_time_s,cpu_time_s";
  for (std::size_t k = 0; k < nfs; ++k) {
    const std::string p = "nf" + std::to_string(k) + "_";
    o << ',' << p << "regime," << p << "reached_MPa," << p << "crossed_MPa," << p << "arrested,"
      << p << "dilated," << p << "aperture_um," << p << "slipped," << p << "slip_um," << p
      << "activated_tips";
  }
  o << '\n';
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const case_run& r = runs[c];
    o << cases[c].name;
    for (std::size_t a = 0; a < spec.axes.size(); ++a)
      for (const auto& v : spec.axes[a].values)
        o << ',' << csv_field(value_text(*v.get(cases[c].index[a])));
    const toml::table empty;
    const toml::table& m = r.summary ? *r.summary : empty;
    const auto* nat = m["modes"]["natural"].as_array();
    std::string regime = r.exit == 0 ? "" : "failed";
    if (r.exit == 0 && nat)
      for (const auto& nf : *nat)
        if (const auto* t = nf.as_table(); t && rank_of(nf_regime(*t)) > rank_of(regime))
          regime = nf_regime(*t);
    auto opt = [&](auto v) { return v ? number(double(*v)) : std::string(); };
    o << ',' << r.status << ',' << r.exit << ',' << csv_field(r.error) << ',' << csv_field(regime)
      << ',' << mpa(m["characteristic_loads"]["hf_initiation"]) << ','
      << mpa(m["characteristic_loads"]["approaching"]) << ','
      << mpa(m["characteristic_loads"]["nf_initiation"]) << ','
      << opt(m["modes"]["balance_failures"].value<std::int64_t>()) << ','
      << csv_field(m["stop_reason"].value_or(std::string())) << ','
      << opt(m["steps"].value<std::int64_t>()) << ',' << opt(m["particles"].value<std::int64_t>())
      << ',' << opt(m["threads"].value<std::int64_t>()) << ','
      << opt(m["run_time_s"].value<double>()) << ',' << opt(m["cpu_time_s"].value<double>());
    for (std::size_t k = 0; k < nfs; ++k) {
      const toml::table* nf = nat && k < nat->size() ? nat->get(k)->as_table() : nullptr;
      if (!nf) {
        o << ",,,,,,,,,";
        continue;
      }
      const toml::table& t = *nf;
      auto flag = [](std::optional<bool> b) {
        return b ? std::string(*b ? "yes" : "no") : std::string();
      };
      const auto ap = t["aperture_m"].value<double>(), sl = t["slip_m"].value<double>();
      const auto* tips = t["activated_tips"].as_array();
      o << ',' << nf_regime(t) << ',' << mpa(t["reached"]) << ',' << mpa(t["crossed"]) << ','
        << flag(t["arrested"].value<bool>()) << ',' << flag(t["dilated"].value<bool>()) << ','
        << (ap ? number(*ap * 1e6, "%.1f") : "") << ',' << flag(t["slipped"].value<bool>()) << ','
        << (sl ? number(*sl * 1e6, "%.1f") : "") << ',' << (tips ? tips->size() : 0);
    }
    o << '\n';
  }
  iksph::io::write_file_atomic(dir / "sweep.csv", o.str());

  toml::array axes;
  for (const auto& a : spec.axes) {
    toml::array fields;
    for (const auto& f : a.fields) fields.push_back(f);
    axes.push_back(toml::table{{"fields", std::move(fields)}, {"values", a.values.front()}});
  }
  toml::table meta{
      {"name", spec.name},
      {"sweep_file", fs::absolute(spec.file).lexically_normal().string()},
      {"base", spec.base.string()},
      {"resolution", spec.resolution ? std::int64_t(*spec.resolution) : std::int64_t(0)},
      {"cases", std::int64_t(cases.size())},
      {"axes", std::move(axes)}};
  std::ostringstream j;
  j << toml::json_formatter{meta} << '\n';
  iksph::io::write_file_atomic(dir / "sweep.json", j.str());
}

/// scripts/plot_sweep.py: $IKSPH_SCRIPTS_DIR, else the source tree the app was built from.
void draw_charts(const fs::path& dir) {
  fs::path script;
  std::vector<const char*> dirs{std::getenv("IKSPH_SCRIPTS_DIR")};
#ifdef IKSPH_APP_SCRIPTS_DIR
  dirs.push_back(IKSPH_APP_SCRIPTS_DIR);
#endif
  for (const char* d : dirs)
    if (d && fs::exists(fs::path(d) / "plot_sweep.py")) {
      script = fs::path(d) / "plot_sweep.py";
      break;
    }
  if (script.empty()) {
    std::fprintf(
        stderr,
        "iksph sweep: charts not drawn: scripts/plot_sweep.py not found (set IKSPH_SCRIPTS_DIR)\n");
    return;
  }
  const std::string py = access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) env.emplace_back(*e);
  try {
    const pid_t pid = spawn({py, script.string(), dir.string()}, env, {}, {}, false, true);
    int ws = 0;
    while (waitpid(pid, &ws, 0) < 0 && errno == EINTR) {
    }
    if (exit_code(ws) != 0)
      std::fprintf(stderr, "iksph sweep: charts not drawn: %s exited with status %d\n",
                   script.string().c_str(), exit_code(ws));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "iksph sweep: charts not drawn: %s\n", e.what());
  }
}

/// Holds <dir>/sweep.lock (flock) for the life of the sweep and its cases (the descriptor is
/// inherited by them), so that a second sweep cannot run the same cases at the same time.
void lock_directory(const fs::path& dir) {
  const fs::path lock = dir / "sweep.lock";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot open '" + lock.string() + "': " + std::strerror(errno));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const std::string pid = last_line(lock);
    ::close(fd);
    throw std::runtime_error("another iksph sweep is running in " + dir.string() +
                             (pid.empty() ? "" : " (pid " + pid + ")") +
                             "; wait for it to finish or stop it");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (ftruncate(fd, 0) != 0 || ::write(fd, pid.data(), pid.size()) != ssize_t(pid.size()))
    throw std::runtime_error("cannot write '" + lock.string() + "'");
  // fd stays open (and locked) until the process exits
}

}  // namespace

int run_sweep(const sweep_spec& spec, const sweep_options& opt) {
  const fs::path dir = fs::absolute(spec.directory).lexically_normal();
  fs::create_directories(dir / "scenes");
  lock_directory(dir);
  const std::vector<sweep_case> cases = make_cases(spec);
  std::vector<case_run> runs(cases.size());
  std::printf("iksph sweep %s: %zu cases of %s into %s, %d at a time\n", spec.name.c_str(),
              cases.size(), spec.base.string().c_str(), dir.string().c_str(), spec.jobs);
  std::fflush(stdout);
  const std::vector<std::string> env = child_environment(spec.jobs);
  std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
  std::size_t next = 0, done = 0;
  auto finish = [&](std::size_t c) {
    case_run& r = runs[c];
    r.status = status_of(r.exit);
    if (r.exit != 0) {
      r.error = last_line(r.dir / err_file);
      if (r.error.empty())
        r.error = r.exit >= 128 ? "killed by signal " + std::to_string(r.exit - 128) : "no message";
    }
    if (fs::exists(r.dir / files::summary) && r.exit == 0) {
      try {
        r.summary = json::parse(read_text(r.dir / files::summary));
      } catch (const std::exception& e) {
        r.status = "failed";
        r.error = "cannot read " + (r.dir / files::summary).string() + ": " + e.what();
      }
    }
    if (r.what != case_run::action::keep)
      iksph::io::write_file_atomic(r.dir / status_file, "exit = " + std::to_string(r.exit) +
                                                            "\nerror = " + toml_string(r.error) +
                                                            "\nwall_s = " + number(r.wall, "%.3f") +
                                                            "\n");
    std::printf("[%zu/%zu] %s\n", ++done, cases.size(), case_line(spec, cases[c], r).c_str());
    std::fflush(stdout);
  };
  while (next < cases.size() || !running.empty()) {
    while (next < cases.size() && running.size() < std::size_t(spec.jobs)) {
      const std::size_t c = next++;
      case_run& r = runs[c];
      r.dir = dir / cases[c].name;
      r.scene = dir / "scenes" / (cases[c].name + ".toml");
      try {
        prepare(cases[c], r);
        if (r.what == case_run::action::keep) {
          finish(c);
          continue;
        }
        std::vector<std::string> argv{opt.executable.string()};
        if (r.what == case_run::action::resume) {
          argv.insert(argv.end(), {"resume", r.dir.string(), "--quiet"});
        } else {
          argv.insert(argv.end(), {"run", r.scene.string(), "--output", r.dir.string(), "--quiet"});
          if (cases[c].resolution)
            argv.insert(argv.end(), {"--resolution", std::to_string(*cases[c].resolution)});
        }
        const bool append = r.what == case_run::action::resume;
        running[spawn(argv, env, r.dir / log_file, r.dir / err_file, append)] = {
            c, std::chrono::steady_clock::now()};
      } catch (const std::exception& e) {
        r.exit = 2;
        std::ofstream(r.dir / err_file, std::ios::app) << "iksph sweep: " << e.what() << "\n";
        finish(c);
      }
    }
    if (running.empty()) continue;
    int ws = 0;
    const pid_t pid = waitpid(-1, &ws, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t c = it->second.first;
    runs[c].wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    runs[c].exit = exit_code(ws);
    running.erase(it);
    finish(c);
  }
  write_table(spec, cases, runs, dir);
  const auto failed =
      std::count_if(runs.begin(), runs.end(), [](const case_run& r) { return r.status != "ok"; });
  if (opt.plots) draw_charts(dir);
  std::printf("iksph sweep %s: %zu cases, %zu ok, %ld failed; table %s\n", spec.name.c_str(),
              cases.size(), cases.size() - std::size_t(failed), long(failed),
              (dir / "sweep.csv").string().c_str());
  return failed ? 2 : 0;
}

}  // namespace iksph_app
