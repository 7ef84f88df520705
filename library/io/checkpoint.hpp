// HDF5 checkpoints (OUTDIR/checkpoint_*.h5 of the output contract): the complete state of
// a run, from which a restarted run continues bit-for-bit. The API is a small hierarchy of
// named datasets, "components/ice/temperature"; groups are created from the '/' in the
// name. Doubles are stored as IEEE 754 64-bit little-endian (H5T_IEEE_F64LE) and integers
// as signed 64-bit (H5T_STD_I64LE); on the machines we run on these equal the memory
// layout, so HDF5 copies the bits unchanged and every value, including -0.0, denormals,
// infinities and NaN payloads, reads back identical. Strings are fixed-length UTF-8.
//
// A CheckpointWriter writes "<path>.tmp" and renames it to `path` only in close(), after
// the data reached the disk: a run killed mid-checkpoint leaves the previous checkpoint
// (or none) under the final name, never a half-written one. A writer destroyed without
// close() (e.g. during unwinding) discards its temporary file.
//
// Errors: a file that cannot be opened or written, a missing dataset or one of another
// type or shape throw xdem::InputError located at the file, naming the file and the
// dataset. Misuse (an invalid or repeated name, writing after close) throws
// std::invalid_argument / std::logic_error. HDF5's own printing of its error stack is
// switched off; its innermost message is appended to ours instead. HDF5 (serial build)
// is not thread-safe: use checkpoints from one thread at a time.
//
// Both classes implement the engine's state interfaces (core/state_archive.hpp), through
// which the modules save and restore themselves without knowing about HDF5.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/state_archive.hpp"

namespace xdem::io {

using Vec3 = StateVec3;

class CheckpointWriter : public StateWriter {
 public:
  explicit CheckpointWriter(std::string path);
  ~CheckpointWriter() override;
  CheckpointWriter(CheckpointWriter&& other) noexcept;
  CheckpointWriter& operator=(CheckpointWriter&&) = delete;
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  // Names are '/'-separated paths ("components/ice/temperature"); a leading '/' is
  // optional; empty components are refused. Each name can be written once.
  void write(const std::string& name, const std::vector<double>& values) override;        // 1-D, N
  void write(const std::string& name, const std::vector<std::int64_t>& values) override;  // 1-D, N
  void write(const std::string& name, const std::vector<Vec3>& values) override;          // 2-D, N x 3
  void write_scalar(const std::string& name, double value) override;                      // scalar
  void write_int(const std::string& name, std::int64_t value) override;                   // scalar
  void write_string(const std::string& name, const std::string& value) override;  // no '\0' inside

  // Closes the file, syncs it to disk and renames it to path(). Further writes throw.
  void close();

  const std::string& path() const override { return path_; }

 private:
  // hid_t is std::int64_t (checked in the .cpp), so hdf5.h stays out of this header.
  std::int64_t create_dataset(const std::string& name, std::int64_t file_type, std::int64_t space);
  void write_array(const std::string& name, std::int64_t file_type, std::int64_t mem_type,
                   const std::vector<std::uint64_t>& extent, const void* data);

  std::string path_;
  std::int64_t file_ = -1;  // hid_t of the open "<path>.tmp"; -1 once closed
};

class CheckpointReader : public StateReader {
 public:
  explicit CheckpointReader(std::string path);
  ~CheckpointReader() override;
  CheckpointReader(CheckpointReader&& other) noexcept;
  CheckpointReader& operator=(CheckpointReader&&) = delete;
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  bool has(const std::string& name) const override;       // a dataset or group of that name exists
  bool is_group(const std::string& name) const override;  // exists and is a group ("" or "/" = root)
  // Names (not paths) of the members of a group, sorted; InputError if it is not a group.
  std::vector<std::string> children(const std::string& group = "/") const override;

  // Each requires the stored type and shape it names (1-D for vectors, N x 3 for Vec3,
  // a scalar dataspace for the single values); anything else is an InputError.
  std::vector<double> read_doubles(const std::string& name) const override;     // 8-byte floats
  std::vector<std::int64_t> read_ints(const std::string& name) const override;  // integers fitting int64
  std::vector<Vec3> read_vec3s(const std::string& name) const override;
  double read_scalar(const std::string& name) const override;
  std::int64_t read_int(const std::string& name) const override;
  std::string read_string(const std::string& name) const override;  // fixed or variable length

  const std::string& path() const override { return path_; }

 private:
  std::string path_;
  std::int64_t file_ = -1;
};

}  // namespace xdem::io
