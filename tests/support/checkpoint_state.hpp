// A checkpoint read back for bit-for-bit comparisons (restart, outputs that must not
// change the result): every dataset under a group, recursively, as path -> raw doubles
// (integer datasets widened to double, exactly), and two such states required identical
// with memcmp, so that -0 differs from 0 and a NaN equals itself, as bits do. Include after
// catch2/catch.hpp (check_identical reports through Catch2).
#pragma once

#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/checkpoint.hpp"

namespace xdem::testing {

using CheckpointState = std::map<std::string, std::vector<double>>;

inline void collect(const io::CheckpointReader& r, const std::string& group, CheckpointState& out) {
  for (const auto& child : r.children(group)) {
    const std::string path = group == "/" ? child : group + "/" + child;
    if (r.is_group(path)) collect(r, path, out);
    else {
      try {
        out[path] = r.read_doubles(path);
      } catch (const InputError&) {
        try {
          for (auto v : r.read_ints(path)) out[path].push_back(static_cast<double>(v));
        } catch (const InputError&) {
          out[path] = {};  // neither doubles nor ints (strings): present, compared by name only
        }
      }
    }
  }
}

// Every dataset under `group` of the checkpoint ("components": the state of every component).
inline CheckpointState checkpoint_state(const std::filesystem::path& file, const std::string& group = "components") {
  CheckpointState out;
  collect(io::CheckpointReader(file.string()), group, out);
  return out;
}

inline void check_identical(const CheckpointState& a, const CheckpointState& b) {
  REQUIRE(a.size() == b.size());
  REQUIRE_FALSE(a.empty());
  for (const auto& [path, values] : a) {
    INFO(path);
    REQUIRE(b.count(path) == 1);
    REQUIRE(values.size() == b.at(path).size());
    // (an empty dataset has no data pointer to hand to memcmp)
    if (!values.empty()) CHECK(std::memcmp(values.data(), b.at(path).data(), values.size() * sizeof(double)) == 0);
  }
}

}  // namespace xdem::testing
