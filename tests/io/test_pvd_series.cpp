// The .pvd series is parsed back with VTK's XML parser (independent of PvdSeries::read)
// and with PvdSeries::read; times must survive exactly, and restart truncation must keep
// exactly the entries at or before the restart time.
#include <catch2/catch.hpp>

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/error.hpp"
#include "io/pvd_series.hpp"
#include "io_test_util.hpp"

using namespace xdem::io;
using xdem::io::test::WhatContains;
using xdem::io::test::TempDir;

namespace {

struct Parsed {
  std::string type;
  std::vector<std::pair<double, std::string>> entries;
};

Parsed parse_with_vtk(const std::string& path) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  REQUIRE(parser->Parse() == 1);
  vtkXMLDataElement* root = parser->GetRootElement();
  REQUIRE(root != nullptr);
  Parsed out;
  REQUIRE(std::string(root->GetName()) == "VTKFile");
  out.type = root->GetAttribute("type");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  REQUIRE(collection != nullptr);
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    REQUIRE(std::string(e->GetName()) == "DataSet");
    out.entries.emplace_back(std::strtod(e->GetAttribute("timestep"), nullptr), e->GetAttribute("file"));
  }
  return out;
}

}  // namespace

TEST_CASE("PvdSeries: a new series is a valid empty collection at once", "[io][pvd]") {
  TempDir dir;
  const std::string path = dir.file("particles.pvd");
  PvdSeries series(path);
  REQUIRE(std::filesystem::exists(path));
  const Parsed p = parse_with_vtk(path);
  CHECK(p.type == "Collection");
  CHECK(p.entries.empty());
}

TEST_CASE("PvdSeries: every append rewrites the file, times are exact", "[io][pvd]") {
  TempDir dir;
  const std::string path = dir.file("particles.pvd");
  const std::vector<double> times{0.0, 1e-300, 0.1, 0.30000000000000004, 1.0 / 3.0, 2.0 / 3.0, 600.0, 1e300};
  PvdSeries series(path);
  for (std::size_t k = 0; k < times.size(); ++k) {
    series.append(times[k], "particles_" + std::to_string(k) + ".vtp");
    // The file is complete after each append: a crash here would leave k+1 entries.
    const Parsed p = parse_with_vtk(path);
    REQUIRE(p.entries.size() == k + 1);
    CHECK(p.entries.back().first == times[k]);  // exact, not approximate
    CHECK(p.entries.back().second == "particles_" + std::to_string(k) + ".vtp");
  }
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  const auto read = PvdSeries::read(path);
  REQUIRE(read.size() == times.size());
  for (std::size_t k = 0; k < times.size(); ++k) CHECK(read[k].time == times[k]);
  // The shortest exact text is what the file holds.
  const std::string text = xdem::io::test::slurp(path);
  CHECK(text.find("timestep=\"0.1\"") != std::string::npos);
  CHECK(text.find("timestep=\"0.30000000000000004\"") != std::string::npos);
}

TEST_CASE("PvdSeries: times must increase and file names must be given", "[io][pvd]") {
  TempDir dir;
  PvdSeries series(dir.file("s.pvd"));
  series.append(1.0, "a.vtp");
  CHECK_THROWS_MATCHES(series.append(1.0, "b.vtp"), std::invalid_argument, WhatContains({"not after"}));
  CHECK_THROWS_AS(series.append(0.5, "b.vtp"), std::invalid_argument);
  CHECK_THROWS_AS(series.append(2.0, ""), std::invalid_argument);
  CHECK(parse_with_vtk(dir.file("s.pvd")).entries.size() == 1);
}

TEST_CASE("PvdSeries: file names with XML special characters survive", "[io][pvd]") {
  TempDir dir;
  PvdSeries series(dir.file("s.pvd"));
  series.append(0.0, "a&b<c>\"d'.vtp");
  const Parsed p = parse_with_vtk(dir.file("s.pvd"));
  REQUIRE(p.entries.size() == 1);
  CHECK(p.entries[0].second == "a&b<c>\"d'.vtp");
}

TEST_CASE("PvdSeries: resume reloads the series, truncate_after drops later entries", "[io][pvd]") {
  TempDir dir;
  const std::string path = dir.file("particles.pvd");
  {
    PvdSeries series(path);
    for (int k = 0; k <= 5; ++k) series.append(0.1 * k, std::string("p") + std::to_string(k) + ".vtp");
  }
  PvdSeries resumed(path, PvdSeries::Open::Resume);
  REQUIRE(resumed.entries().size() == 6);
  CHECK(resumed.entries()[3].time == 0.1 * 3);
  CHECK(resumed.entries()[3].file == "p3.vtp");

  // Restart at exactly the time of entry 2: it is kept, 3..5 go.
  CHECK(resumed.truncate_after(0.1 * 2) == 3);
  REQUIRE(resumed.entries().size() == 3);
  Parsed p = parse_with_vtk(path);
  REQUIRE(p.entries.size() == 3);
  CHECK(p.entries.back().second == "p2.vtp");

  CHECK_THROWS_AS(resumed.append(0.2, "again.vtp"), std::invalid_argument);
  resumed.append(0.25, "p3b.vtp");
  p = parse_with_vtk(path);
  REQUIRE(p.entries.size() == 4);
  CHECK(p.entries.back().first == 0.25);
  CHECK(p.entries.back().second == "p3b.vtp");

  CHECK(resumed.truncate_after(-1.0) == 4);
  CHECK(parse_with_vtk(path).entries.empty());
}

TEST_CASE("PvdSeries: resume of a missing or malformed file is an InputError at the file", "[io][pvd]") {
  TempDir dir;
  const std::string missing = dir.file("missing.pvd");
  try {
    PvdSeries s(missing, PvdSeries::Open::Resume);
    FAIL("expected an InputError");
  } catch (const xdem::InputError& e) {
    CHECK(e.where().file == missing);
    CHECK_THAT(e.what(), Catch::Matchers::Contains("not found"));
  }

  const std::string broken = dir.file("broken.pvd");
  xdem::io::test::spit(broken, "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"1\"");
  CHECK_THROWS_AS(PvdSeries(broken, PvdSeries::Open::Resume), xdem::InputError);

  const std::string other = dir.file("other.pvd");
  xdem::io::test::spit(other, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"><PolyData/></VTKFile>\n");
  CHECK_THROWS_MATCHES(PvdSeries(other, PvdSeries::Open::Resume), xdem::InputError,
                       WhatContains({"not a ParaView series"}));

  const std::string bad_time = dir.file("bad_time.pvd");
  xdem::io::test::spit(bad_time,
                       "<VTKFile type=\"Collection\"><Collection>"
                       "<DataSet timestep=\"soon\" file=\"a.vtp\"/></Collection></VTKFile>\n");
  CHECK_THROWS_MATCHES(PvdSeries(bad_time, PvdSeries::Open::Resume), xdem::InputError,
                       WhatContains({"'soon' is not a number"}));
}
