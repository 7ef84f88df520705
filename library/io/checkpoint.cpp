#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <type_traits>

#include "core/error.hpp"

namespace xdem::io {

// The header stores handles as std::int64_t so that it does not need hdf5.h.
static_assert(std::is_same_v<hid_t, std::int64_t>, "hid_t is expected to be a 64-bit integer (HDF5 >= 1.10)");
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are written as N x 3 contiguous doubles");

namespace {

void quiet_hdf5() {
  // HDF5 prints its whole error stack to stderr by default; our messages name the file
  // and dataset instead, with HDF5's innermost reason appended.
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

herr_t innermost(unsigned n, const H5E_error2_t* e, void* client_data) {
  auto* text = static_cast<std::string*>(client_data);
  if (n == 0 && e && e->desc) *text = e->desc;
  return 0;
}

// The most specific message on HDF5's error stack (then cleared), or "".
std::string hdf5_reason() {
  std::string text;
  if (H5Eget_num(H5E_DEFAULT) > 0) H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &text);
  H5Eclear2(H5E_DEFAULT);
  return text;
}

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  const std::string reason = hdf5_reason();
  throw InputError(SourceLocation{file, 0, 0}, message + (reason.empty() ? "" : " (HDF5: " + reason + ")"));
}

// Closes an HDF5 handle at scope exit, so that an exception leaks nothing.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset(hid_t id) {
    if (id_ >= 0) closer_(id_);
    id_ = id;
  }

 private:
  hid_t id_;
  Closer closer_;
};

// "/a//b/" style names are refused rather than guessed at; returns the components.
std::vector<std::string> split_name(const std::string& name, bool allow_root) {
  std::vector<std::string> parts;
  std::string_view rest(name);
  if (!rest.empty() && rest.front() == '/') rest.remove_prefix(1);
  if (rest.empty()) {
    if (allow_root) return parts;
    throw std::invalid_argument("checkpoint: empty dataset name '" + name + "'");
  }
  while (true) {
    const std::size_t slash = rest.find('/');
    std::string part(rest.substr(0, slash));
    if (part.empty() || part == "." || part == "..")
      throw std::invalid_argument("checkpoint: invalid name '" + name + "' (empty, '.' or '..' component)");
    parts.push_back(std::move(part));
    if (slash == std::string_view::npos) break;
    rest.remove_prefix(slash + 1);
  }
  return parts;
}

std::string join_name(const std::vector<std::string>& parts, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) out += (i ? "/" : "") + parts[i];
  return out;
}

// Type of the object at `name` (H5I_GROUP, H5I_DATASET, ...), or H5I_BADID when absent.
// Walks the components because H5Lexists fails (rather than answering no) when an
// intermediate group is missing.
H5I_type_t object_type(hid_t file, const std::vector<std::string>& parts) {
  if (parts.empty()) return H5I_GROUP;
  for (std::size_t i = 1; i <= parts.size(); ++i) {
    const std::string prefix = join_name(parts, i);
    if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return H5I_BADID;
    }
    Handle object(H5Oopen(file, prefix.c_str(), H5P_DEFAULT), H5Oclose);
    if (!object.valid()) {
      H5Eclear2(H5E_DEFAULT);
      return H5I_BADID;
    }
    const H5I_type_t type = H5Iget_type(object.get());
    if (i == parts.size()) return type;
    if (type != H5I_GROUP) return H5I_BADID;
  }
  return H5I_BADID;
}

void sync_file(const std::string& path) {
  // HDF5 writes through stdio-like buffers but never fsyncs; without this, a power cut
  // after the rename could leave an empty file under the checkpoint's name.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string describe_type(hid_t type) {
  const std::size_t size = H5Tget_size(type);
  switch (H5Tget_class(type)) {
    case H5T_FLOAT: return std::to_string(8 * size) + "-bit floats";
    case H5T_INTEGER:
      return std::to_string(8 * size) + "-bit " + (H5Tget_sign(type) == H5T_SGN_NONE ? "unsigned " : "") +
             "integers";
    case H5T_STRING: return "a string";
    case H5T_COMPOUND: return "compound data";
    default: return "data of another HDF5 type";
  }
}

}  // namespace

// ---------------------------------------------------------------- CheckpointWriter ----

CheckpointWriter::CheckpointWriter(std::string path) : path_(std::move(path)) {
  quiet_hdf5();
  const std::string tmp = path_ + ".tmp";
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  // STRONG: closing the file closes anything still open in it, so close() cannot be
  // left pending by a forgotten handle.
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  file_ = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (file_ < 0) fail(path_, "cannot create checkpoint file '" + tmp + "'");
}

CheckpointWriter::CheckpointWriter(CheckpointWriter&& other) noexcept
    : path_(std::move(other.path_)), file_(other.file_) {
  other.file_ = -1;
}

CheckpointWriter::~CheckpointWriter() {
  if (file_ < 0) return;
  // Not closed: the checkpoint is incomplete by definition, so it must not survive.
  H5Fclose(file_);
  H5Eclear2(H5E_DEFAULT);
  std::remove((path_ + ".tmp").c_str());
}

hid_t CheckpointWriter::create_dataset(const std::string& name, hid_t file_type, hid_t space) {
  if (file_ < 0) throw std::logic_error("checkpoint '" + path_ + "': write of '" + name + "' after close()");
  const std::vector<std::string> parts = split_name(name, false);
  // Create the groups along the way, refusing to reuse a dataset as a group.
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::vector<std::string> prefix(parts.begin(), parts.begin() + static_cast<std::ptrdiff_t>(i));
    const H5I_type_t type = object_type(file_, prefix);
    const std::string group = join_name(parts, i);
    if (type == H5I_GROUP) continue;
    if (type != H5I_BADID)
      throw std::invalid_argument("checkpoint '" + path_ + "': cannot write '" + name + "', '" + group +
                                  "' is a dataset, not a group");
    Handle g(H5Gcreate2(file_, group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail(path_, "cannot create group '" + group + "' in checkpoint '" + path_ + "'");
  }
  if (object_type(file_, parts) != H5I_BADID)
    throw std::invalid_argument("checkpoint '" + path_ + "': '" + join_name(parts, parts.size()) +
                                "' is written twice");
  const std::string full = join_name(parts, parts.size());
  hid_t dataset = H5Dcreate2(file_, full.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (dataset < 0) fail(path_, "cannot create dataset '" + full + "' in checkpoint '" + path_ + "'");
  return dataset;
}

// One write path for every numeric shape: create, write, close.
void CheckpointWriter::write_array(const std::string& name, hid_t file_type, hid_t mem_type,
                                   const std::vector<std::uint64_t>& extent, const void* data) {
  const std::vector<hsize_t> dims(extent.begin(), extent.end());
  Handle space(dims.empty() ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
               H5Sclose);
  if (!space.valid()) fail(path_, "cannot create a dataspace for '" + name + "' in checkpoint '" + path_ + "'");
  Handle dataset(create_dataset(name, file_type, space.get()), H5Dclose);
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  // An empty vector has no buffer to pass; an empty dataset needs no write.
  if (count > 0 && H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(path_, "cannot write dataset '" + name + "' to checkpoint '" + path_ + "'");
}

void CheckpointWriter::write(const std::string& name, const std::vector<double>& values) {
  write_array(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                {values.size()}, values.data());
}

void CheckpointWriter::write(const std::string& name, const std::vector<std::int64_t>& values) {
  write_array(name, H5T_STD_I64LE, H5T_NATIVE_INT64,
                {values.size()}, values.data());
}

void CheckpointWriter::write(const std::string& name, const std::vector<Vec3>& values) {
  write_array(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                {values.size(), 3}, values.data());
}

void CheckpointWriter::write_scalar(const std::string& name, double value) {
  write_array(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {},
                &value);
}

void CheckpointWriter::write_int(const std::string& name, std::int64_t value) {
  write_array(name, H5T_STD_I64LE, H5T_NATIVE_INT64, {},
                &value);
}

void CheckpointWriter::write_string(const std::string& name, const std::string& value) {
  if (value.find('\0') != std::string::npos)
    throw std::invalid_argument("checkpoint '" + path_ + "': string '" + name + "' contains a NUL character");
  // Fixed length, NUL-padded: an empty string still needs one byte of storage.
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle dataset(create_dataset(name, type.get(), space.get()), H5Dclose);
  const char nul = '\0';
  if (H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, value.empty() ? &nul : value.data()) < 0)
    fail(path_, "cannot write string '" + name + "' to checkpoint '" + path_ + "'");
}

void CheckpointWriter::close() {
  if (file_ < 0) throw std::logic_error("checkpoint '" + path_ + "': close() called twice");
  const std::string tmp = path_ + ".tmp";
  const herr_t status = H5Fclose(file_);
  file_ = -1;
  if (status < 0) {
    std::string reason = hdf5_reason();
    std::remove(tmp.c_str());
    throw InputError(SourceLocation{path_, 0, 0}, "cannot finish checkpoint file '" + tmp + "'" +
                                                      (reason.empty() ? "" : " (HDF5: " + reason + ")"));
  }
  sync_file(tmp);
  if (std::rename(tmp.c_str(), path_.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw InputError(SourceLocation{path_, 0, 0},
                     "cannot rename '" + tmp + "' to '" + path_ + "': " + std::strerror(e));
  }
}

// ---------------------------------------------------------------- CheckpointReader ----

CheckpointReader::CheckpointReader(std::string path) : path_(std::move(path)) {
  quiet_hdf5();
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec))
    throw InputError(SourceLocation{path_, 0, 0}, "checkpoint file not found: '" + path_ + "'");
  if (H5Fis_hdf5(path_.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw InputError(SourceLocation{path_, 0, 0}, "'" + path_ + "' is not an HDF5 checkpoint file");
  }
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG);
  file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, fapl.get());
  if (file_ < 0) fail(path_, "cannot open checkpoint file '" + path_ + "'");
}

CheckpointReader::CheckpointReader(CheckpointReader&& other) noexcept
    : path_(std::move(other.path_)), file_(other.file_) {
  other.file_ = -1;
}

CheckpointReader::~CheckpointReader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool CheckpointReader::has(const std::string& name) const {
  return object_type(file_, split_name(name, true)) != H5I_BADID;
}

bool CheckpointReader::is_group(const std::string& name) const {
  return object_type(file_, split_name(name, true)) == H5I_GROUP;
}

std::vector<std::string> CheckpointReader::children(const std::string& group) const {
  const std::vector<std::string> parts = split_name(group, true);
  const std::string full = parts.empty() ? "/" : join_name(parts, parts.size());
  const H5I_type_t type = object_type(file_, parts);
  if (type == H5I_BADID) fail(path_, "group '" + full + "' not found in checkpoint '" + path_ + "'");
  if (type != H5I_GROUP) fail(path_, "'" + full + "' in checkpoint '" + path_ + "' is a dataset, not a group");
  Handle g(H5Gopen2(file_, full.c_str(), H5P_DEFAULT), H5Gclose);
  H5G_info_t info;
  if (!g.valid() || H5Gget_info(g.get(), &info) < 0)
    fail(path_, "cannot read group '" + full + "' of checkpoint '" + path_ + "'");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t length = H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (length < 0) fail(path_, "cannot list group '" + full + "' of checkpoint '" + path_ + "'");
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(length));
    names.push_back(std::move(name));
  }
  return names;
}

namespace {

enum class Want { Float64, Int64, String };

// Opens dataset `name`, checks its element type and its rank (-1: scalar dataspace),
// and returns the extent. Every failure is an InputError naming file and dataset.
std::vector<hsize_t> open_checked(const std::string& file_path, hid_t file, const std::string& name, Want want,
                                  int rank, const std::string& wanted, Handle& dataset_out) {
  const std::vector<std::string> parts = split_name(name, false);
  const std::string full = join_name(parts, parts.size());
  const H5I_type_t type = object_type(file, parts);
  if (type == H5I_BADID) fail(file_path, "dataset '" + full + "' not found in checkpoint '" + file_path + "'");
  if (type != H5I_DATASET)
    fail(file_path, "'" + full + "' in checkpoint '" + file_path + "' is a group, not a dataset");
  hid_t dataset = H5Dopen2(file, full.c_str(), H5P_DEFAULT);
  if (dataset < 0) fail(file_path, "cannot open dataset '" + full + "' in checkpoint '" + file_path + "'");
  dataset_out.reset(dataset);

  Handle dtype(H5Dget_type(dataset), H5Tclose);
  bool ok = false;
  switch (H5Tget_class(dtype.get())) {
    case H5T_FLOAT: ok = want == Want::Float64 && H5Tget_size(dtype.get()) == 8; break;
    case H5T_INTEGER: {
      // Any integer that converts to int64 without loss.
      const std::size_t size = H5Tget_size(dtype.get());
      ok = want == Want::Int64 && (H5Tget_sign(dtype.get()) == H5T_SGN_NONE ? size < 8 : size <= 8);
      break;
    }
    case H5T_STRING: ok = want == Want::String; break;
    default: break;
  }
  if (!ok)
    fail(file_path, "dataset '" + full + "' in checkpoint '" + file_path + "' holds " + describe_type(dtype.get()) +
                        ", expected " + wanted);

  Handle space(H5Dget_space(dataset), H5Sclose);
  const int ndims = H5Sget_simple_extent_ndims(space.get());
  const bool scalar = H5Sget_simple_extent_type(space.get()) == H5S_SCALAR;
  std::vector<hsize_t> dims(ndims > 0 ? static_cast<std::size_t>(ndims) : 0);
  if (ndims > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  const bool shape_ok = rank < 0 ? scalar : (!scalar && ndims == rank);
  if (!shape_ok || (rank == 2 && dims[1] != 3)) {
    std::string shape = scalar ? "a scalar" : "an array of shape (";
    if (!scalar) {
      for (std::size_t i = 0; i < dims.size(); ++i) shape += (i ? " x " : "") + std::to_string(dims[i]);
      shape += ")";
    }
    const std::string expected = rank < 0 ? "a scalar" : rank == 1 ? "a 1-D array" : "an N x 3 array";
    fail(file_path, "dataset '" + full + "' in checkpoint '" + file_path + "' is " + shape + ", expected " + expected);
  }
  return dims;
}

void read_all(const std::string& file_path, const std::string& name, hid_t dataset, hid_t mem_type, void* buffer,
              hsize_t count) {
  if (count > 0 && H5Dread(dataset, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer) < 0)
    fail(file_path, "cannot read dataset '" + name + "' from checkpoint '" + file_path + "'");
}

}  // namespace

std::vector<double> CheckpointReader::read_doubles(const std::string& name) const {
  Handle dataset(-1, H5Dclose);
  const auto dims = open_checked(path_, file_, name, Want::Float64, 1, "a 1-D array of 64-bit floats", dataset);
  std::vector<double> values(dims[0]);
  read_all(path_, name, dataset.get(), H5T_NATIVE_DOUBLE, values.data(), dims[0]);
  return values;
}

std::vector<std::int64_t> CheckpointReader::read_ints(const std::string& name) const {
  Handle dataset(-1, H5Dclose);
  const auto dims = open_checked(path_, file_, name, Want::Int64, 1, "a 1-D array of integers", dataset);
  std::vector<std::int64_t> values(dims[0]);
  read_all(path_, name, dataset.get(), H5T_NATIVE_INT64, values.data(), dims[0]);
  return values;
}

std::vector<Vec3> CheckpointReader::read_vec3s(const std::string& name) const {
  Handle dataset(-1, H5Dclose);
  const auto dims = open_checked(path_, file_, name, Want::Float64, 2, "an N x 3 array of 64-bit floats", dataset);
  std::vector<Vec3> values(dims[0]);
  read_all(path_, name, dataset.get(), H5T_NATIVE_DOUBLE, values.data(), dims[0] * 3);
  return values;
}

double CheckpointReader::read_scalar(const std::string& name) const {
  Handle dataset(-1, H5Dclose);
  open_checked(path_, file_, name, Want::Float64, -1, "a scalar 64-bit float", dataset);
  double value = 0.0;
  read_all(path_, name, dataset.get(), H5T_NATIVE_DOUBLE, &value, 1);
  return value;
}

std::int64_t CheckpointReader::read_int(const std::string& name) const {
  Handle dataset(-1, H5Dclose);
  open_checked(path_, file_, name, Want::Int64, -1, "a scalar integer", dataset);
  std::int64_t value = 0;
  read_all(path_, name, dataset.get(), H5T_NATIVE_INT64, &value, 1);
  return value;
}

std::string CheckpointReader::read_string(const std::string& name) const {
  Handle dataset(-1, H5Dclose);
  open_checked(path_, file_, name, Want::String, -1, "a string", dataset);
  Handle file_type(H5Dget_type(dataset.get()), H5Tclose);
  Handle mem_type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (H5Tis_variable_str(file_type.get()) > 0) {
    // Variable-length strings (as h5py writes them): HDF5 allocates, we copy and free.
    H5Tset_size(mem_type.get(), H5T_VARIABLE);
    H5Tset_cset(mem_type.get(), H5Tget_cset(file_type.get()));
    char* text = nullptr;
    read_all(path_, name, dataset.get(), mem_type.get(), &text, 1);
    std::string value = text ? text : "";
    Handle space(H5Dget_space(dataset.get()), H5Sclose);
#if H5_VERSION_GE(1, 12, 0)
    H5Treclaim(mem_type.get(), space.get(), H5P_DEFAULT, &text);
#else
    H5Dvlen_reclaim(mem_type.get(), space.get(), H5P_DEFAULT, &text);
#endif
    return value;
  }
  const std::size_t size = H5Tget_size(file_type.get());
  H5Tset_size(mem_type.get(), size);
  H5Tset_strpad(mem_type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(mem_type.get(), H5Tget_cset(file_type.get()));
  std::string value(size, '\0');
  read_all(path_, name, dataset.get(), mem_type.get(), value.data(), 1);
  // NUL padding (and a NUL terminator, for other writers) is not part of the string.
  value.resize(std::strlen(value.c_str()));
  return value;
}

}  // namespace xdem::io
