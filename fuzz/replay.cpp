// Replays fuzz inputs through the fuzz target without libFuzzer (any compiler, no sanitizers
// needed): `fuzz_replay FILE_OR_DIR...` feeds every regular file (directories: their files,
// sorted by name) to LLVMFuzzerTestOneInput of fuzz_scene.cpp. A finding aborts the process
// (invariant) or escapes as an exception (other than scene_error); otherwise it prints the count
// and exits 0. Used by the ctest fuzz/replay_corpus over fuzz/corpus/ and the shipped scenes.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

void replay(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE_OR_DIRECTORY...\n", argv[0]);
    return 2;
  }
  std::size_t count = 0;
  std::string current;
  try {
    for (int a = 1; a < argc; ++a) {
      const std::filesystem::path arg = argv[a];
      std::vector<std::filesystem::path> files;
      if (std::filesystem::is_directory(arg)) {
        for (const auto& e : std::filesystem::directory_iterator(arg))
          if (e.is_regular_file()) files.push_back(e.path());
        std::sort(files.begin(), files.end());
      } else {
        files.push_back(arg);
      }
      for (const auto& f : files) {
        current = f.string();
        replay(f);
        ++count;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_replay: %s: uncaught exception: %s\n", current.c_str(), e.what());
    return 1;
  }
  if (count == 0) {
    std::fprintf(stderr, "fuzz_replay: no input files\n");
    return 1;
  }
  std::printf("fuzz_replay: %zu inputs, no finding\n", count);
  std::fflush(stdout);
  return 0;
}
