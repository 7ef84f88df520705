// HDF5 checkpoints: the stored types and bits are checked with the raw HDF5 API (so the
// file is right, not merely self-consistent), the reader round trip is checked bit for
// bit, a checkpoint/restart of a small chaotic computation must continue identically,
// and the error messages must name the file and dataset.
#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io_test_util.hpp"

using namespace xdem::io;
using xdem::io::test::WhatContains;
using xdem::io::test::TempDir;

namespace {

std::vector<double> awkward_doubles() {
  double nan_payload;
  const std::uint64_t bits = 0x7ff8dead0000beefULL;
  std::memcpy(&nan_payload, &bits, sizeof bits);
  return {0.0,
          -0.0,
          0.1,
          1.0 / 3.0,
          -2.0 / 3.0,
          std::numeric_limits<double>::denorm_min(),
          -std::numeric_limits<double>::denorm_min() * 12345,
          std::numeric_limits<double>::min(),
          std::numeric_limits<double>::max(),
          std::numeric_limits<double>::epsilon(),
          std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(),
          nan_payload,
          6.02214076e23,
          273.15};
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Raw HDF5: type of a dataset, equal to a predefined one?
bool stored_as(const std::string& file, const std::string& name, hid_t expected) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  REQUIRE(d >= 0);
  hid_t t = H5Dget_type(d);
  const bool equal = H5Tequal(t, expected) > 0;
  H5Tclose(t);
  H5Dclose(d);
  H5Fclose(f);
  return equal;
}

std::vector<double> raw_read_doubles(const std::string& file, const std::string& name) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  REQUIRE(d >= 0);
  hid_t s = H5Dget_space(d);
  const auto n = H5Sget_simple_extent_npoints(s);
  std::vector<double> out(static_cast<std::size_t>(n));
  REQUIRE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0);
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

}  // namespace

TEST_CASE("Checkpoint: doubles are IEEE F64LE and round-trip bit for bit", "[io][checkpoint]") {
  TempDir dir;
  const std::string path = dir.file("checkpoint_000001.h5");
  const std::vector<double> values = awkward_doubles();
  {
    CheckpointWriter w(path);
    w.write("components/ice/temperature", values);
    w.write_scalar("time", 0.1 + 0.2);
    w.write_scalar("components/ice/minus_zero", -0.0);
    w.close();
  }
  CHECK(stored_as(path, "components/ice/temperature", H5T_IEEE_F64LE));
  CHECK(stored_as(path, "time", H5T_IEEE_F64LE));
  CHECK(same_bits(raw_read_doubles(path, "components/ice/temperature"), values));

  CheckpointReader r(path);
  CHECK(same_bits(r.read_doubles("components/ice/temperature"), values));
  CHECK(same_bits(r.read_doubles("/components/ice/temperature"), values));  // leading '/' allowed
  const double t = r.read_scalar("time");
  const double expected_t = 0.1 + 0.2;
  CHECK(std::memcmp(&t, &expected_t, sizeof t) == 0);
  CHECK(std::signbit(r.read_scalar("components/ice/minus_zero")));
}

TEST_CASE("Checkpoint: integers, N x 3 vectors, strings and empty arrays", "[io][checkpoint]") {
  TempDir dir;
  const std::string path = dir.file("c.h5");
  const std::vector<std::int64_t> ids{0, -1, 42, std::numeric_limits<std::int64_t>::min(),
                                      std::numeric_limits<std::int64_t>::max()};
  const std::vector<Vec3> positions{{0.1, 0.2, 0.3}, {-0.0, 1e-310, 1.0 / 3.0}};
  const std::string yaml = "components:\n  ice:\n    diameter: 36 mm  # \xC3\xB8 \xE2\x80\x94 UTF-8\n";
  {
    CheckpointWriter w(path);
    w.write("particles/id", ids);
    w.write("particles/position", positions);
    w.write_int("step", 123456789012345LL);
    w.write_string("input/flowsheet", yaml);
    w.write_string("input/empty", "");
    w.write("empty/doubles", std::vector<double>{});
    w.write("empty/ints", std::vector<std::int64_t>{});
    w.write("empty/vectors", std::vector<Vec3>{});
    w.close();
  }
  CHECK(stored_as(path, "particles/id", H5T_STD_I64LE));
  CHECK(stored_as(path, "step", H5T_STD_I64LE));
  CHECK(stored_as(path, "particles/position", H5T_IEEE_F64LE));
  const std::vector<double> raw = raw_read_doubles(path, "particles/position");
  REQUIRE(raw.size() == 6);
  CHECK(raw[3] == -0.0);
  CHECK(raw[5] == 1.0 / 3.0);

  CheckpointReader r(path);
  CHECK(r.read_ints("particles/id") == ids);
  const auto p = r.read_vec3s("particles/position");
  REQUIRE(p.size() == 2);
  CHECK(std::memcmp(p.data(), positions.data(), sizeof(Vec3) * 2) == 0);
  CHECK(r.read_int("step") == 123456789012345LL);
  CHECK(r.read_string("input/flowsheet") == yaml);
  CHECK(r.read_string("input/empty").empty());
  CHECK(r.read_doubles("empty/doubles").empty());
  CHECK(r.read_ints("empty/ints").empty());
  CHECK(r.read_vec3s("empty/vectors").empty());
}

TEST_CASE("Checkpoint: has, is_group and children describe the hierarchy", "[io][checkpoint]") {
  TempDir dir;
  const std::string path = dir.file("c.h5");
  {
    CheckpointWriter w(path);
    w.write_scalar("time", 1.0);
    w.write("components/ice/temperature", std::vector<double>{1, 2});
    w.write("components/ice/radius", std::vector<double>{3});
    w.write("components/water/mass", std::vector<double>{4});
    w.close();
  }
  CheckpointReader r(path);
  CHECK(r.has("time"));
  CHECK(r.has("components"));
  CHECK(r.has("components/ice/temperature"));
  CHECK_FALSE(r.has("components/ice/pressure"));
  CHECK_FALSE(r.has("nothing/at/all"));
  CHECK_FALSE(r.has("time/below_a_dataset"));
  CHECK(r.is_group("/"));
  CHECK(r.is_group("components/ice"));
  CHECK_FALSE(r.is_group("time"));
  CHECK(r.children() == std::vector<std::string>{"components", "time"});
  CHECK(r.children("components") == std::vector<std::string>{"ice", "water"});
  CHECK(r.children("/components/ice") == std::vector<std::string>{"radius", "temperature"});
  CHECK_THROWS_MATCHES(r.children("time"), xdem::InputError, WhatContains({"not a group"}));
  CHECK_THROWS_MATCHES(r.children("components/steam"), xdem::InputError, WhatContains({"not found"}));
}

TEST_CASE("Checkpoint: the final name appears only on close, an abandoned writer leaves nothing", "[io][checkpoint]") {
  TempDir dir;
  const std::string path = dir.file("checkpoint.h5");
  {
    CheckpointWriter w(path);
    w.write_scalar("time", 1.0);
    w.close();
  }
  {
    CheckpointWriter w(path);
    w.write_scalar("time", 2.0);
    CHECK(std::filesystem::exists(path + ".tmp"));
    CheckpointReader old(path);  // the previous checkpoint is still the one under the name
    CHECK(old.read_scalar("time") == 1.0);
    // destroyed without close(): as if the run died here
  }
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  CHECK(CheckpointReader(path).read_scalar("time") == 1.0);
  {
    CheckpointWriter w(path);
    w.write_scalar("time", 3.0);
    w.close();
    CHECK_THROWS_AS(w.write_scalar("later", 1.0), std::logic_error);
    CHECK_THROWS_AS(w.close(), std::logic_error);
  }
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  CHECK(CheckpointReader(path).read_scalar("time") == 3.0);
}

TEST_CASE("Checkpoint: a checkpoint that cannot be created is an InputError at the file", "[io][checkpoint]") {
  TempDir dir;
  const std::string path = dir.file("no_such_dir/checkpoint.h5");
  try {
    CheckpointWriter w(path);
    FAIL("expected an InputError");
  } catch (const xdem::InputError& e) {
    CHECK(e.where().file == path);
    CHECK_THAT(e.message(), Catch::Matchers::StartsWith("cannot create checkpoint file '" + path + ".tmp'") &&
                                Catch::Matchers::Contains("(HDF5: "));
  }
}

TEST_CASE("Checkpoint: misuse of names is refused", "[io][checkpoint]") {
  TempDir dir;
  CheckpointWriter w(dir.file("c.h5"));
  w.write_scalar("a/b", 1.0);
  CHECK_THROWS_MATCHES(w.write_scalar("a/b", 2.0), std::invalid_argument, WhatContains({"written twice"}));
  CHECK_THROWS_MATCHES(w.write_scalar("a/b/c", 2.0), std::invalid_argument,
                       WhatContains({"'a/b' is a dataset"}));
  CHECK_THROWS_AS(w.write_scalar("", 1.0), std::invalid_argument);
  CHECK_THROWS_AS(w.write_scalar("a//c", 1.0), std::invalid_argument);
  CHECK_THROWS_AS(w.write_scalar("a/../c", 1.0), std::invalid_argument);
  CHECK_THROWS_AS(w.write_string("s", std::string("a\0b", 3)), std::invalid_argument);
  w.write_scalar("a/c", 2.0);  // the writer is still usable after refused names
  w.close();
  CHECK(CheckpointReader(dir.file("c.h5")).read_scalar("a/c") == 2.0);
}

TEST_CASE("Checkpoint: read errors are InputErrors naming the file and the dataset", "[io][checkpoint]") {
  TempDir dir;
  const std::string path = dir.file("c.h5");
  {
    CheckpointWriter w(path);
    w.write("components/ice/temperature", std::vector<double>{1, 2});
    w.write("ids", std::vector<std::int64_t>{1, 2});
    w.write_scalar("time", 1.0);
    w.close();
  }

  const std::string missing = dir.file("missing.h5");
  try {
    CheckpointReader r(missing);
    FAIL("expected an InputError");
  } catch (const xdem::InputError& e) {
    CHECK(e.where().file == missing);
    CHECK(e.where().line == 0);
    CHECK(e.message() == "checkpoint file not found: '" + missing + "'");
  }

  const std::string text = dir.file("text.h5");
  xdem::io::test::spit(text, "not hdf5 at all\n");
  CHECK_THROWS_MATCHES(CheckpointReader(text), xdem::InputError, WhatContains({"is not an HDF5"}));

  CheckpointReader r(path);
  try {
    (void)r.read_doubles("components/ice/pressure");
    FAIL("expected an InputError");
  } catch (const xdem::InputError& e) {
    CHECK(e.where().file == path);
    CHECK(e.message() == "dataset 'components/ice/pressure' not found in checkpoint '" + path + "'");
  }
  CHECK_THROWS_MATCHES(r.read_doubles("steam/temperature"), xdem::InputError,
                       WhatContains({"'steam/temperature' not found"}));
  CHECK_THROWS_MATCHES(r.read_ints("components/ice/temperature"), xdem::InputError,
                       WhatContains({"'components/ice/temperature'", "holds 64-bit floats, expected a 1-D array of integers"}));
  CHECK_THROWS_MATCHES(r.read_doubles("ids"), xdem::InputError,
                       WhatContains({"holds 64-bit integers"}));
  CHECK_THROWS_MATCHES(r.read_string("time"), xdem::InputError, WhatContains({"expected a string"}));
  CHECK_THROWS_MATCHES(r.read_scalar("components/ice/temperature"), xdem::InputError,
                       WhatContains({"is an array of shape (2), expected a scalar"}));
  CHECK_THROWS_MATCHES(r.read_doubles("time"), xdem::InputError,
                       WhatContains({"is a scalar, expected a 1-D array"}));
  CHECK_THROWS_MATCHES(r.read_vec3s("components/ice/temperature"), xdem::InputError,
                       WhatContains({"expected an N x 3 array"}));
  CHECK_THROWS_MATCHES(r.read_doubles("components/ice"), xdem::InputError,
                       WhatContains({"is a group, not a dataset"}));
}

TEST_CASE("Checkpoint: reads strings and integers as other HDF5 writers store them", "[io][checkpoint]") {
  TempDir dir;
  const std::string path = dir.file("foreign.h5");
  {
    // As h5py writes a str: a variable-length UTF-8 string; and a 32-bit integer array.
    hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t d = H5Dcreate2(f, "note", t, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const char* text = "variable length";
    H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text);
    H5Dclose(d);
    H5Sclose(s);
    H5Tclose(t);
    const hsize_t n = 3;
    const int small[3] = {-5, 0, 7};
    s = H5Screate_simple(1, &n, nullptr);
    d = H5Dcreate2(f, "small", H5T_STD_I32BE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, small);
    H5Dclose(d);
    H5Sclose(s);
    H5Fclose(f);
  }
  CheckpointReader r(path);
  CHECK(r.read_string("note") == "variable length");
  CHECK(r.read_ints("small") == std::vector<std::int64_t>{-5, 0, 7});
}

TEST_CASE("Checkpoint: a restarted computation continues bit for bit", "[io][checkpoint]") {
  // A chaotic map amplifies any lost bit within a few dozen steps, so equality after
  // 200 steps shows the state came back exactly.
  struct State {
    std::vector<double> x;
    std::int64_t step = 0;
    double time = 0.0;
  };
  auto advance = [](State& s) {
    for (double& v : s.x) v = 3.99 * v * (1.0 - v);
    s.step += 1;
    s.time += 0.1;
  };
  State straight{{0.1, 0.2, 1.0 / 3.0, 0.7071067811865476}};
  State first = straight;
  for (int i = 0; i < 200; ++i) advance(straight);

  TempDir dir;
  const std::string path = dir.file("checkpoint_000100.h5");
  for (int i = 0; i < 100; ++i) advance(first);
  {
    CheckpointWriter w(path);
    w.write("state/x", first.x);
    w.write_int("state/step", first.step);
    w.write_scalar("state/time", first.time);
    w.close();
  }
  CheckpointReader r(path);
  State restarted{r.read_doubles("state/x"), r.read_int("state/step"), r.read_scalar("state/time")};
  for (int i = 0; i < 100; ++i) advance(restarted);
  CHECK(same_bits(restarted.x, straight.x));
  CHECK(restarted.step == straight.step);
  CHECK(std::memcmp(&restarted.time, &straight.time, sizeof(double)) == 0);
}
