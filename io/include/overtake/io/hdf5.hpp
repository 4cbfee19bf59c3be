// The HDF5 layer used by every module: RAII handles, typed datasets and attributes, chunked and
// compressed time series, units as attributes, and atomic files.
//
// Every file carries root attributes `schema` (e.g. "overtake.snapshots"), `schema_version`,
// `build_version` and `created_utc`, and a string dataset `/configuration` with the effective
// configuration (YAML) of the run that wrote it. A file is written under a temporary name
// (`<name>.tmp-<pid>`) and renamed to its final name by commit(); a File destroyed without
// commit() removes its temporary, and a killed process leaves only the temporary behind. So no
// half-written file ever carries its final name.
//
// Every HDF5 return code is checked; a failure throws FileError naming the file, the object and
// HDF5's own message.
#pragma once

#include <hdf5.h>

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "overtake/base/error.hpp"

namespace overtake::io::h5 {

/// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  ~Handle();
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void close();

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

/// What identifies a file's content: checked when it is opened again.
struct FileIdentity {
  std::string schema;          ///< e.g. "overtake.snapshots"
  int schema_version = 1;
  std::string configuration;   ///< effective configuration (YAML text), may be empty
};

class TimeSeries;

/// A group (or the file's root group): datasets, attributes and subgroups.
class Group {
 public:
  /// `input`: the group of a file opened for reading, whose failures are base::BadFile (exit 2).
  Group(Handle handle, std::string file, std::string path, bool input = false);

  Group create_group(const std::string& name);
  Group group(const std::string& name) const;
  bool exists(const std::string& name) const;
  std::vector<std::string> children() const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  // Datasets. `units` is stored as the dataset's "units" attribute when not empty.
  void write(const std::string& name, std::span<const double> data, const std::string& units = "");
  void write(const std::string& name, std::span<const float> data, const std::string& units = "");
  void write(const std::string& name, std::span<const std::int32_t> data, const std::string& units = "");
  void write(const std::string& name, std::span<const std::int64_t> data, const std::string& units = "");
  void write(const std::string& name, std::span<const std::uint8_t> data, const std::string& units = "");
  /// Row-major [rows, cols] on disk whatever Eigen's storage order.
  void write(const std::string& name, const Eigen::MatrixXd& matrix, const std::string& units = "");
  void write(const std::string& name, const Eigen::MatrixXf& matrix, const std::string& units = "");
  void write_string(const std::string& name, const std::string& text);
  void write_strings(const std::string& name, const std::vector<std::string>& texts);

  std::vector<double> read_doubles(const std::string& name) const;
  std::vector<float> read_floats(const std::string& name) const;
  std::vector<std::int32_t> read_int32(const std::string& name) const;
  std::vector<std::int64_t> read_int64(const std::string& name) const;
  std::vector<std::uint8_t> read_uint8(const std::string& name) const;
  Eigen::MatrixXd read_matrix(const std::string& name) const;
  Eigen::MatrixXf read_matrix_float(const std::string& name) const;
  std::string read_string(const std::string& name) const;
  std::vector<std::string> read_strings(const std::string& name) const;
  std::vector<hsize_t> shape(const std::string& name) const;

  // Attributes of this group (object = "") or of a named child dataset or group.
  void set_attribute(const std::string& attr, double value, const std::string& object = "");
  void set_attribute(const std::string& attr, std::int64_t value, const std::string& object = "");
  void set_attribute(const std::string& attr, const std::string& value, const std::string& object = "");
  void set_attribute(const std::string& attr, const char* value, const std::string& object = "") {
    set_attribute(attr, std::string(value), object);
  }
  void set_attribute(const std::string& attr, std::span<const double> values, const std::string& object = "");
  void set_attribute(const std::string& attr, const std::vector<std::string>& values, const std::string& object = "");
  bool has_attribute(const std::string& attr, const std::string& object = "") const;
  double attribute_double(const std::string& attr, const std::string& object = "") const;
  std::int64_t attribute_int(const std::string& attr, const std::string& object = "") const;
  std::string attribute_string(const std::string& attr, const std::string& object = "") const;
  std::vector<double> attribute_doubles(const std::string& attr, const std::string& object = "") const;
  std::vector<std::string> attribute_strings(const std::string& attr, const std::string& object = "") const;

  /// A growing [rows, columns] double dataset, chunked and deflate-compressed, with the column
  /// names and units as attributes "columns" and "units".
  TimeSeries create_time_series(const std::string& name, const std::vector<std::string>& columns,
                                const std::vector<std::string>& units, hsize_t chunk_rows = 1024);
  TimeSeries open_time_series(const std::string& name);

  hid_t id() const { return handle_.get(); }

 protected:
  std::string where(const std::string& name) const;
  // The failures of this group: base::BadFile for a file opened for reading (a corrupt input),
  // base::FileError otherwise. They hide the namespace's functions of the same names.
  [[noreturn]] void raise(const std::string& what) const;
  [[noreturn]] void fail(const std::string& file, const std::string& what) const;
  hid_t check(hid_t id, const std::string& file, const std::string& what) const;
  void check(herr_t rc, const std::string& file, const std::string& what, int) const;
  Handle open_object(const std::string& object) const;
  template <class T>
  void write_numeric(const std::string& name, const T* data, const std::vector<hsize_t>& shape, hid_t type,
                     const std::string& units);
  template <class T>
  std::vector<T> read_numeric(const std::string& name, hid_t type, H5T_class_t type_class, std::vector<hsize_t>* shape) const;

  Handle handle_;
  std::string file_;
  std::string path_;
  bool input_ = false;
};

/// An HDF5 file. Create writes to a temporary name; commit() makes it final.
class File : public Group {
 public:
  /// Creates `final_path` (its temporary, until commit) with the identity attributes.
  static File create(const std::filesystem::path& final_path, const FileIdentity& identity);
  /// Opens for reading, checking the schema name and that its version is <= max_version.
  static File open(const std::filesystem::path& path, const std::string& schema, int max_version);
  /// Opens for reading without a schema check (inspection tools).
  static File open_any(const std::filesystem::path& path);

  File(File&&) noexcept = default;
  File& operator=(File&&) noexcept = default;
  ~File();

  /// Flushes, closes and renames the temporary to the final name.
  void commit();
  /// Flushes buffered data to disk (the file keeps its temporary name).
  void flush();
  const std::filesystem::path& final_path() const { return final_path_; }
  const std::filesystem::path& temporary_path() const { return temporary_path_; }
  /// Reads every numeric array of the file once, in bounded slabs, so that HDF5 checks each
  /// chunk against its checksum; throws base::BadFile naming the first array that fails.
  void verify_arrays() const;
  std::string schema() const { return attribute_string("schema"); }
  int schema_version() const { return static_cast<int>(attribute_int("schema_version")); }

 private:
  File(Handle handle, std::filesystem::path final_path, std::filesystem::path temporary_path, bool writable);
  std::filesystem::path final_path_;
  std::filesystem::path temporary_path_;
  bool writable_ = false;
  bool committed_ = false;
};

/// Rows appended to a chunked 2-D dataset. Rows are buffered and written a chunk at a time (and
/// on flush()); the destructor writes what is left.
class TimeSeries {
 public:
  TimeSeries(Handle dataset, std::string file, std::string path, std::size_t columns, hsize_t rows, hsize_t chunk_rows);
  TimeSeries(TimeSeries&&) noexcept = default;
  TimeSeries& operator=(TimeSeries&&) noexcept = default;
  ~TimeSeries();

  void append(std::span<const double> row);
  void flush();
  /// Flushes and releases the dataset, so that the file can be committed while this object lives.
  void close();
  hsize_t rows() const { return rows_written_ + buffered_rows(); }
  std::size_t columns() const { return columns_; }

 private:
  hsize_t buffered_rows() const { return columns_ ? buffer_.size() / columns_ : 0; }
  Handle dataset_;
  std::string file_;
  std::string path_;
  std::size_t columns_ = 0;
  hsize_t rows_written_ = 0;
  hsize_t chunk_rows_ = 1024;
  std::vector<double> buffer_;
};

/// Throws FileError naming `file` and `what`, with HDF5's error stack (cleared) as the reason: a
/// full disk, a size limit or a failed checksum said as such.
[[noreturn]] void fail(const std::string& file, const std::string& what);
/// As fail(), for a file being read: base::BadFile (a corrupt input, exit status 2).
[[noreturn]] void fail_reading(const std::string& file, const std::string& what);

/// The build version written into every output ("<project version>+<git describe>").
const char* build_version();
/// The time now, UTC, as ISO 8601 ("2026-12-20T21:04:05Z"): the `created_utc` of every file.
std::string utc_now();

}  // namespace overtake::io::h5
