// The saved state of a run as seen by the engine modules: named vectors of doubles,
// integers and 3-vectors, scalars and strings in a '/'-separated hierarchy
// ("components/bed/dem/particles/position"). A module saves and restores itself through
// these two interfaces, so it needs no file format: the HDF5 checkpoints of the output
// contract (io/checkpoint.hpp, OUTDIR/checkpoint_*.h5) implement them, and a restarted run
// that reads back what was written continues bit-for-bit. Keeping the interface here lets
// the dependencies run one way (core <- dem, core <- io) with no module linking io.
//
// Contract of an implementation: every value reads back with the bits it was written
// with; each name is written once; a reader throws InputError (located at the archive,
// naming the dataset) for a missing name or one of another type or shape.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace xdem {

using StateVec3 = std::array<double, 3>;

class StateWriter {
 public:
  virtual ~StateWriter() = default;
  virtual void write(const std::string& name, const std::vector<double>& values) = 0;
  virtual void write(const std::string& name, const std::vector<std::int64_t>& values) = 0;
  virtual void write(const std::string& name, const std::vector<StateVec3>& values) = 0;
  virtual void write_scalar(const std::string& name, double value) = 0;
  virtual void write_int(const std::string& name, std::int64_t value) = 0;
  virtual void write_string(const std::string& name, const std::string& value) = 0;
  // Where the state goes (a file name), for messages.
  virtual const std::string& path() const = 0;
};

class StateReader {
 public:
  virtual ~StateReader() = default;
  virtual bool has(const std::string& name) const = 0;       // a dataset or group of that name
  virtual bool is_group(const std::string& name) const = 0;
  // Names (not paths) of the members of a group, sorted.
  virtual std::vector<std::string> children(const std::string& group) const = 0;
  virtual std::vector<double> read_doubles(const std::string& name) const = 0;
  virtual std::vector<std::int64_t> read_ints(const std::string& name) const = 0;
  virtual std::vector<StateVec3> read_vec3s(const std::string& name) const = 0;
  virtual double read_scalar(const std::string& name) const = 0;
  virtual std::int64_t read_int(const std::string& name) const = 0;
  virtual std::string read_string(const std::string& name) const = 0;
  // Where the state comes from (a file name): errors about its content are located there.
  virtual const std::string& path() const = 0;

  // Every float vector under a group, recursively, by its path relative to the group
  // ("heat", "state/solid/water"): the named state of a component part.
  std::vector<std::pair<std::string, std::vector<double>>> read_doubles_under(const std::string& group) const {
    std::vector<std::pair<std::string, std::vector<double>>> out;
    collect_doubles(group, "", out);
    return out;
  }

 private:
  void collect_doubles(const std::string& group, const std::string& prefix,
                       std::vector<std::pair<std::string, std::vector<double>>>& out) const {
    for (const auto& child : children(group)) {
      const std::string path = group + "/" + child;
      if (is_group(path)) collect_doubles(path, prefix + child + "/", out);
      else out.emplace_back(prefix + child, read_doubles(path));
    }
  }
};

}  // namespace xdem
