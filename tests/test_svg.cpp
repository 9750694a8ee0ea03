// `ibrrt plan --svg` pictures that a viewer opens: no line longer than svg.hpp's bound (4,096
// characters), a large tree drawn as a stated, deterministic subset, and rsvg-convert (librsvg,
// libxml2: Debian's librsvg2-bin) renders the result to a PNG. Without rsvg-convert the test
// fails: the check it makes is the point of the test.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include "support/cli.hpp"

#ifdef IBRRT_CLI

using ibrrt::host::Json;
using namespace ibrrt::test;

namespace {

// Runs `ibrrt plan ARGS --json --svg FILE`; returns the report.
Json plan(const std::string& args, const fs::path& svg) {
  const CliRun r = run_cli("plan " + args + " --json --svg '" + svg.string() + "'");
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  return parse_object(r.out);
}

std::size_t longest_line(const std::string& s) {
  std::size_t longest = 0, start = 0;
  while (start <= s.size()) {
    std::size_t end = s.find('\n', start);
    if (end == std::string::npos) end = s.size();
    longest = std::max(longest, end - start);
    start = end + 1;
  }
  return longest;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// Renders svg with rsvg-convert; checks the PNG: its signature and size (IHDR) and that it
// is not nearly empty. Returns its byte size.
std::uintmax_t render(const fs::path& svg, double width, double height) {
  REQUIRE_MESSAGE(shell("command -v rsvg-convert >/dev/null 2>&1") == 0,
                  "rsvg-convert is missing: apt-get install librsvg2-bin (scripts/setup.sh)");
  const fs::path png = fs::path(svg).replace_extension(".png");
  const fs::path err = temp_dir() / "rsvg.txt";
  const int code = shell("rsvg-convert -o '" + png.string() + "' '" + svg.string() + "' 2>'" +
                         err.string() + "'");
  INFO("rsvg-convert: " << read_file(err));
  REQUIRE(code == 0);
  REQUIRE(fs::exists(png));
  const std::string bytes = read_file(png);
  REQUIRE(bytes.size() > 24);
  CHECK(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  auto be32 = [&bytes](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  CHECK(be32(16) == static_cast<std::uint32_t>(std::ceil(width)));
  CHECK(be32(20) == static_cast<std::uint32_t>(std::ceil(height)));
  CHECK(bytes.size() > 20000);  // a drawn tree, not a blank page
  return fs::file_size(png);
}

double attribute(const std::string& svg, const std::string& name) {
  const std::size_t at = svg.find(name + "=\"");
  REQUIRE(at != std::string::npos);
  return std::stod(svg.substr(at + name.size() + 2));
}

}  // namespace

TEST_CASE("svg: a tree within the edge limit is drawn whole, in bounded lines, and renders") {
  const fs::path svg = temp_dir() / "whole.svg";
  const auto v = plan("builtin:cluttered-a --iterations 20000 --seed 1", svg);
  const std::string s = read_file(svg);
  // Every live node but the two roots has one edge to its parent.
  const double edges = field(v, "nodes").get<double>() - 2;
  CHECK(edges > 15000);
  CHECK(static_cast<double>(count(s, "M")) == edges);  // the only 'M's are path moves
  CHECK(longest_line(s) <= 4096);
  CHECK(count(s, "<path ") > 10);  // split into many elements
  CHECK(s.find("drawn in part") == std::string::npos);
  render(svg, attribute(s, "width"), attribute(s, "height"));
}

TEST_CASE("svg: above the limit a stated, deterministic subset is drawn, and renders") {
  // The limit lowered so that the asan build runs it in seconds; the default is 50,000 edges.
  const fs::path svg = temp_dir() / "part.svg", again = temp_dir() / "part-again.svg";
  const auto v = plan("builtin:cluttered-a --iterations 30000 --seed 2 --svg-max-edges 4000", svg);
  const std::string s = read_file(svg);
  const double edges = field(v, "nodes").get<double>() - 2;
  REQUIRE(edges > 4000);
  CHECK(count(s, "M") == 4000);
  CHECK(longest_line(s) <= 4096);
  CHECK(s.find("Trees drawn in part: 4,000 of ") != std::string::npos);
  CHECK(count(s, "Trees drawn in part") == 2);  // in the title and in the caption
  CHECK(s.find("within 4 of the best path") != std::string::npos);  // 2% of 200
  CHECK(s.find("<polyline") != std::string::npos);                  // the path, whole
  // Same run, same picture.
  (void)plan("builtin:cluttered-a --iterations 30000 --seed 2 --svg-max-edges 4000", again);
  CHECK(read_file(again) == s);
  render(svg, attribute(s, "width"), attribute(s, "height"));

  // 3D: two views, the same subset in each.
  const fs::path svg3 = temp_dir() / "part3.svg";
  (void)plan("builtin:barriers-3d --iterations 6000 --seed 1 --svg-max-edges 1000", svg3);
  const std::string s3 = read_file(svg3);
  CHECK(count(s3, "M") == 2000);
  CHECK(longest_line(s3) <= 4096);
  CHECK(s3.find("Trees drawn in part: 1,000 of ") != std::string::npos);
  render(svg3, attribute(s3, "width"), attribute(s3, "height"));
}

TEST_CASE("svg: clean up") { fs::remove_all(temp_dir()); }

#else
TEST_CASE("the ibrrt binary is not built" * doctest::skip()) {}
#endif
