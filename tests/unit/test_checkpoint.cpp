// Checkpoint/restart (io/checkpoint.hpp): round trip bit-identical, and every kind of bad file
// refused with a message naming the file and the reason, leaving the stepper unchanged.
// (The SIGKILL test is tests/restart.)
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "iksph/drive/checkpoint.hpp"
#include "iksph/presets/elastic_solid.hpp"

#include "restart/scene.hpp"

namespace {

namespace fs = std::filesystem;

fs::path temp_path(const char* name) { return fs::temp_directory_path() / name; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void dump(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}

template <class Stepper>
void require_refused(Stepper& s, const fs::path& p, const char* reason) {
  const std::size_t step = s.step_count();
  try {
    iksph::read_checkpoint(s, p);
    FAIL("read_checkpoint accepted a bad file (" << reason << ")");
  } catch (const std::runtime_error& e) {
    INFO("message: " << e.what());
    CHECK(std::string(e.what()).find(p.string()) != std::string::npos);
    CHECK(std::string(e.what()).find(reason) != std::string::npos);
  }
  CHECK(s.step_count() == step);
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("checkpoint: a restored stepper continues bit-identically", "[checkpoint]") {
  auto a = iksph::testing::make_restart_scene();
  a.run(150);  // failures and flooding have started (about step 100)
  REQUIRE(!a.events().empty());
  const auto path = temp_path("iksph_test_roundtrip.ckpt");
  iksph::write_checkpoint(a, path);
  CHECK(!fs::exists(path.string() + ".tmp"));
  auto b = iksph::testing::make_restart_scene();
  iksph::read_checkpoint(b, path);
  CHECK(b.step_count() == 150);
  CHECK(b.time() == a.time());
  CHECK(b.events().size() == a.events().size());
  a.run(100);
  b.run(100);
  CHECK(bitwise_equal(a.particles().x, b.particles().x));
  CHECK(bitwise_equal(a.particles().v, b.particles().v));
  CHECK(bitwise_equal(a.particles().tau, b.particles().tau));
  CHECK(bitwise_equal(a.particles().state, b.particles().state));
  CHECK(a.events().size() == b.events().size());
  std::printf("checkpoint: %zu bytes for %zu particles; %zu events after 250 steps, identical\n",
              static_cast<std::size_t>(fs::file_size(path)), a.particles().size(),
              a.events().size());
  fs::remove(path);
}

TEST_CASE("checkpoint: bad files are refused naming the file and the reason", "[checkpoint]") {
  auto s = iksph::testing::make_restart_scene();
  s.run(20);
  const auto good = temp_path("iksph_test_good.ckpt"), bad = temp_path("iksph_test_bad.ckpt");
  iksph::write_checkpoint(s, good);
  const std::string bytes = slurp(good);
  auto fresh = iksph::testing::make_restart_scene();

  SECTION("missing") {
    fs::remove(bad);
    require_refused(fresh, bad, "cannot be opened");
  }
  SECTION("empty") {
    dump(bad, "");
    require_refused(fresh, bad, "truncated");
  }
  SECTION("truncated") {
    dump(bad, bytes.substr(0, bytes.size() - 100));
    require_refused(fresh, bad, "truncated");
  }
  SECTION("corrupt payload") {
    std::string c = bytes;
    c[c.size() / 2] = static_cast<char>(c[c.size() / 2] ^ 0x5a);
    dump(bad, c);
    require_refused(fresh, bad, "checksum");
  }
  SECTION("not a checkpoint") {
    std::string c = bytes;
    c[0] = 'X';
    dump(bad, c);
    require_refused(fresh, bad, "bad magic");
  }
  SECTION("newer format version") {
    std::string c = bytes;
    c[8] = static_cast<char>(c[8] + 1);
    dump(bad, c);
    require_refused(fresh, bad, "format version");
  }
  SECTION("another configuration and scene") {
    using elastic = iksph::presets::elastic_solid<2>;
    auto blk = iksph::scene::make_block<2>(
        {iksph::vector_t<double, 2>(0, 0), iksph::vector_t<double, 2>(0.1, 0.1)}, 0.01, 2600.0);
    iksph::stepper<elastic> other(std::move(blk.particles),
                                  {elastic::kernel(0.013), elastic::eos(1e10, 2600),
                                   elastic::stress_model(7e9), elastic::integrator()});
    require_refused(other, good, "different configuration");
  }
  fs::remove(good);
  fs::remove(bad);
}
