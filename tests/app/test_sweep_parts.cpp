// Unit tests of the pieces of `iksph sweep` (app/sweep.hpp, app/json_reader.hpp): the JSON reader
// that reads summary.json back, the field paths, and the cases a sweep file makes. Built by
// app/CMakeLists.txt (target iksph_app_unit, ctest app/unit/sweep_parts) with Catch2's own main.
#define CATCH_CONFIG_MAIN
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <toml++/toml.h>

#include "json_reader.hpp"
#include "scene.hpp"
#include "sweep.hpp"
#include "sweep_detail.hpp"

namespace fs = std::filesystem;
using namespace iksph_app;

TEST_CASE("json reader: what toml++'s json_formatter writes reads back the same", "[app][sweep]") {
  const toml::table t{{"name", "quote \" backslash \\ newline \n tab \t e-acute \xC3\xA9"},
                      {"count", 42},
                      {"negative", -7},
                      {"pi", 3.141592653589793},
                      {"tiny", 1.25e-300},
                      {"flag", true},
                      {"off", false},
                      {"list", toml::array{1, 2.5, "three", toml::array{}, toml::table{}}},
                      {"nested", toml::table{{"inner", toml::table{{"x", 0.1}}}}}};
  std::ostringstream out;
  out << toml::json_formatter{t};
  const toml::table back = json::parse(out.str());
  std::ostringstream again;
  again << toml::json_formatter{back};
  CHECK(again.str() == out.str());
  CHECK(back["count"].is_integer());
  CHECK(back["pi"].is_floating_point());
  CHECK(back["pi"].value<double>() == 3.141592653589793);  // exact: 17 digits round-trip
  CHECK(back["tiny"].value<double>() == 1.25e-300);
  CHECK(back["nested"]["inner"]["x"].value<double>() == 0.1);
}

TEST_CASE("json reader: escapes, surrogate pairs and malformed input", "[app][sweep]") {
  const toml::table t = json::parse(R"({"a": "\u00e9\ud83d\ude00\/", "b": [ -1.5E+2 , 0 ]})");
  CHECK(t["a"].value<std::string>() == "\xC3\xA9\xF0\x9F\x98\x80/");
  CHECK(t["b"][0].value<double>() == -150.0);
  CHECK(t["b"][1].value<std::int64_t>() == 0);
  for (const char* bad : {R"({"a": 1} x)", R"({"a": null})", R"({"a": "open)", R"({"a": "\q"})",
                          R"([1, 2])", R"({"a": 1,})", R"({"a": -})", R"({"a": "\ud83d"})"})
    CHECK_THROWS_AS(json::parse(bad), json::parse_error);
  CHECK_THROWS_WITH(json::parse(R"({"a": null})"), Catch::Contains("byte"));
}

TEST_CASE("sweep field paths resolve into tables and arrays of tables", "[app][sweep]") {
  toml::table t = toml::parse(
      "[confining]\nsigma_x = 1.0\n[[fractures]]\nkind = 'h'\n[[fractures]]\nangle = 50.0\n");
  sweep_detail::slot s;
  CHECK(sweep_detail::resolve(t, "confining.sigma_x", s).empty());
  sweep_detail::assign(s, toml::value<double>(2.5));
  CHECK(t["confining"]["sigma_x"].value<double>() == 2.5);
  CHECK(sweep_detail::resolve(t, "fractures.1.angle", s).empty());
  sweep_detail::assign(s, toml::value<std::int64_t>(90));
  CHECK(t["fractures"][1]["angle"].value<std::int64_t>() == 90);
  CHECK(sweep_detail::resolve(t, "confining.new_key", s).empty());  // the last part may be new
  CHECK(sweep_detail::resolve(t, "fractures.2.angle", s).find("past the end") != std::string::npos);
  CHECK(sweep_detail::resolve(t, "fractures.one.angle", s).find("not an index") !=
        std::string::npos);
  CHECK(sweep_detail::resolve(t, "nothing.x", s).find("has no 'nothing'") != std::string::npos);
  CHECK(sweep_detail::resolve(t, "confining.sigma_x.y", s).find("single value") !=
        std::string::npos);
  CHECK(sweep_detail::resolve(t, "confining..x", s).find("empty component") != std::string::npos);
}

TEST_CASE("a sweep file makes its cases: grid product, linked fields together", "[app][sweep]") {
  const fs::path dir = fs::temp_directory_path() / "iksph_test_sweep_parts";
  fs::create_directories(dir);
  std::ofstream(dir / "base.toml") << "[scene]\nname = 'b'\n[confining]\nsigma_x = 1.0\n"
                                      "[[fractures]]\nangle = 10.0\n[[fractures]]\nangle = 10.0\n";
  std::ofstream(dir / "s.toml") << "[sweep]\nbase = 'base.toml'\nname = 'demo'\n"
                                   "[grid]\nconfining.sigma_x = [2.0, 3.0, 4.0]\n"
                                   "[linked]\nfractures.0.angle = [30.0, 60.0]\n"
                                   "fractures.1.angle = [31.0, 61.0]\n";
  const sweep_spec spec = read_sweep(dir / "s.toml");
  REQUIRE(spec.axes.size() == 2);
  CHECK(spec.case_count() == 6);
  CHECK(spec.directory == fs::path("results") / "demo");
  const auto cases = sweep_detail::make_cases(spec);
  REQUIRE(cases.size() == 6);
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const toml::table t = toml::parse(cases[c].scene_text);
    CHECK(cases[c].name == "case_00" + std::to_string(c));
    CHECK(t["scene"]["name"].value<std::string>() == "demo_" + cases[c].name);
    CHECK(t["confining"]["sigma_x"].value<double>() == 2.0 + double(c / 2));  // first axis slowest
    CHECK(t["fractures"][0]["angle"].value<double>() == (c % 2 ? 60.0 : 30.0));
    CHECK(t["fractures"][1]["angle"].value<double>() == (c % 2 ? 61.0 : 31.0));
  }
  // A resolution axis: each case its own --resolution, the scene unchanged.
  std::ofstream(dir / "res.toml")
      << "[sweep]\nbase = 'base.toml'\n[grid]\nresolution = [100, 200]\n"
         "confining.sigma_x = [5.0]\n";
  const sweep_spec rs = read_sweep(dir / "res.toml");
  CHECK(rs.resolution_axis());
  const auto rc = sweep_detail::make_cases(rs);
  REQUIRE(rc.size() == 2);
  CHECK(rc[0].resolution == 100);
  CHECK(rc[1].resolution == 200);
  CHECK(!toml::parse(rc[1].scene_text).contains("resolution"));
  CHECK(rc[1].scene_text.find("# run at --resolution 200") != std::string::npos);
  std::ofstream(dir / "res_bad.toml")
      << "[sweep]\nbase = 'base.toml'\n[grid]\nresolution = [100.5]\n";
  CHECK_THROWS_WITH(read_sweep(dir / "res_bad.toml"), Catch::Contains("integer in [4, 4000]"));
  std::ofstream(dir / "bad.toml")
      << "[sweep]\nbase = 'base.toml'\n[grid]\nfractures.2.angle = [1.0]\n";
  CHECK_THROWS_WITH(read_sweep(dir / "bad.toml"),
                    Catch::Contains("field 'grid.fractures.2.angle': index 2 is past the end"));
  fs::remove_all(dir);
}
