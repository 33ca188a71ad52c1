// The restart test's program: an uninterrupted run, a run that checkpoints periodically and is
// killed by SIGKILL, and a run resumed from the last checkpoint (tests/restart/run_restart.cmake).
//   restart_tool full    <steps> <out>
//   restart_tool killed  <steps> <every> <kill_at> <checkpoint>
//   restart_tool resume  <steps> <checkpoint> <out>
// <out> is the final state, written as a checkpoint (it holds every field the run carries).
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "iksph/drive/checkpoint.hpp"

#include "scene.hpp"

namespace {
std::size_t count(const char* s) { return static_cast<std::size_t>(std::stoull(s)); }
}  // namespace

int main(int argc, char** argv) try {
  const std::string mode = argc > 1 ? argv[1] : "";
  auto s = iksph::testing::make_restart_scene();
  if (mode == "full" && argc == 4) {
    s.run(count(argv[2]));
    iksph::write_checkpoint(s, argv[3]);
  } else if (mode == "killed" && argc == 6) {
    const std::size_t steps = count(argv[2]), every = count(argv[3]), kill_at = count(argv[4]);
    while (s.step_count() < steps) {
      s.step();
      if (s.step_count() % every == 0) iksph::write_checkpoint(s, argv[5]);
      if (s.step_count() == kill_at) {
        std::printf("restart_tool: SIGKILL at step %zu (%zu events so far)\n", kill_at,
                    s.events().size());
        std::fflush(stdout);
        std::raise(SIGKILL);
      }
    }
  } else if (mode == "resume" && argc == 5) {
    iksph::read_checkpoint(s, argv[3]);
    std::printf("restart_tool: resumed at step %zu (%zu events)\n", s.step_count(),
                s.events().size());
    while (s.step_count() < count(argv[2])) s.step();
    iksph::write_checkpoint(s, argv[4]);
    std::printf("restart_tool: %zu events at the end\n", s.events().size());
  } else {
    std::fprintf(stderr, "usage: restart_tool full|killed|resume ... (see the source)\n");
    return 2;
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "restart_tool: %s\n", e.what());
  return 1;
}
