// The number text of .pvd and probes.csv must read back to the identical double, for
// every bit pattern, and must not depend on the C locale.
#include <catch2/catch.hpp>

#include <clocale>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "core/error.hpp"
#include "io/text_files.hpp"
#include "io_test_util.hpp"

using namespace xdem::io;
using xdem::io::test::WhatContains;

TEST_CASE("format_double / parse_double round-trip every finite double exactly", "[io][text]") {
  std::mt19937_64 rng(20240601);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const auto back = parse_double(format_double(x));
    REQUIRE(back.has_value());
    REQUIRE(std::memcmp(&x, &*back, sizeof x) == 0);
    ++checked;
  }
  CHECK(checked > 190000);
  CHECK(format_double(0.1) == "0.1");
  CHECK(format_double(-0.0) == "-0");
  CHECK(format_double(1e-5) == "1e-05");
  CHECK(format_double(600.0) == "600");
  CHECK(format_double(0.1 + 0.2) == "0.30000000000000004");
  CHECK(format_double(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(format_double(-std::nan("")) == "-nan");
  CHECK(std::isnan(*parse_double("nan")));
  CHECK(*parse_double("+2.5") == 2.5);
  CHECK(*parse_double("1.5E3") == 1500.0);
  CHECK_FALSE(parse_double("").has_value());
  CHECK_FALSE(parse_double("1.5 ").has_value());
  CHECK_FALSE(parse_double("1,5").has_value());
  CHECK_FALSE(parse_double("+-1").has_value());
}

TEST_CASE("format_double ignores a locale with a decimal comma", "[io][text]") {
  const char* previous = std::setlocale(LC_NUMERIC, nullptr);
  const std::string saved = previous ? previous : "C";
  const char* candidates[] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "C.UTF-8"};
  for (const char* name : candidates)
    if (std::setlocale(LC_NUMERIC, name)) break;
  CHECK(format_double(0.5) == "0.5");
  CHECK(*parse_double("0.5") == 0.5);
  std::setlocale(LC_NUMERIC, saved.c_str());
}

TEST_CASE("replace_file swaps contents in whole, read_text_file reports a missing file", "[io][text]") {
  xdem::io::test::TempDir dir;
  const std::string path = dir.file("a.txt");
  replace_file(path, "one\n");
  CHECK(read_text_file(path) == "one\n");
  replace_file(path, "two\n");
  CHECK(read_text_file(path) == "two\n");
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  CHECK_THROWS_MATCHES(read_text_file(dir.file("none.txt")), xdem::InputError, WhatContains({"not found"}));
  CHECK_THROWS_AS(replace_file(dir.file("no_dir/a.txt"), "x"), xdem::InputError);
  CHECK(xml_escape("a<b>&\"c'") == "a&lt;b&gt;&amp;&quot;c&apos;");
}
