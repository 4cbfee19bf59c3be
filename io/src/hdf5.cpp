#include "overtake/io/hdf5.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <system_error>

#include "overtake/base/build_info.hpp"
#include "overtake/base/error.hpp"
#include "overtake/base/input_file.hpp"
#include "overtake/io/text_file.hpp"

namespace overtake::io::h5 {

namespace {

// HDF5 closes the files still open in an exit handler; a file whose last flush failed (a full
// disk) makes that handler crash. Every file here is closed by its owner, so the handler is not
// needed: it is turned off before the library first initialises.
const bool kNoExitHandler = (H5dont_atexit(), true);

// HDF5 prints its error stack to stderr by default; we turn that off once and put HDF5's
// innermost message into our own exceptions instead.
void silence_hdf5_printing() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

herr_t collect_messages(unsigned, const H5E_error2_t* err, void* client) {
  auto* out = static_cast<std::vector<std::string>*>(client);
  if (err && err->desc) out->emplace_back(err->desc);
  return 0;
}

// HDF5's error stack, outermost first, as one parenthesised note that leads with the cause a user
// can act on: a full or size-limited disk, a failed checksum (a corrupt file), a system error.
std::string hdf5_message() {
  std::vector<std::string> stack;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_messages, &stack);
  H5Eclear2(H5E_DEFAULT);
  if (stack.empty()) return {};
  auto any = [&](const char* text) {
    return std::any_of(stack.begin(), stack.end(), [&](const std::string& m) { return m.find(text) != std::string::npos; });
  };
  std::string cause;
  if (any("No space left on device") || any("errno = 28,"))
    cause = "no space left on the device: ";
  else if (any("File too large") || any("errno = 27,"))
    cause = "the file would exceed the size limit: ";
  else if (any("Fletcher32") || any("filter returned failure during read") || any("checksum"))
    cause = "checksum mismatch, the file is corrupt: ";
  std::string detail = stack.front();
  if (cause.empty() && stack.back() != stack.front()) detail += "; " + stack.back();
  return " (" + cause + "HDF5: " + detail + ")";
}

}  // namespace

[[noreturn]] void fail(const std::string& file, const std::string& what) { throw base::FileError(file, what + hdf5_message()); }
[[noreturn]] void fail_reading(const std::string& file, const std::string& what) { throw base::BadFile(file, what + hdf5_message()); }

namespace {

hid_t check(hid_t id, const std::string& file, const std::string& what) {
  if (id < 0) fail(file, what);
  return id;
}

void check(herr_t rc, const std::string& file, const std::string& what, int) {
  if (rc < 0) fail(file, what);
}

Handle string_type(const std::string& file) {
  hid_t t = check(H5Tcopy(H5T_C_S1), file, "cannot create a string type");
  Handle h(t, H5Tclose);
  check(H5Tset_size(t, H5T_VARIABLE), file, "cannot set a string type's size", 0);
  check(H5Tset_cset(t, H5T_CSET_UTF8), file, "cannot set a string type's character set", 0);
  return h;
}

const char* class_name(H5T_class_t c) {
  switch (c) {
    case H5T_INTEGER: return "integer";
    case H5T_FLOAT: return "floating-point";
    case H5T_STRING: return "string";
    default: return "other";
  }
}

}  // namespace

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// --- Handle ------------------------------------------------------------------------------------

Handle::Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    close();
    id_ = other.id_;
    closer_ = other.closer_;
    other.id_ = -1;
  }
  return *this;
}

Handle::~Handle() { close(); }

void Handle::close() {
  if (id_ >= 0 && closer_) closer_(id_);
  id_ = -1;
}

const char* build_version() { return base::kBuildVersion; }

// --- Group -------------------------------------------------------------------------------------

Group::Group(Handle handle, std::string file, std::string path, bool input)
    : handle_(std::move(handle)), file_(std::move(file)), path_(std::move(path)), input_(input) {}

void Group::raise(const std::string& what) const {
  if (input_) throw base::BadFile(file_, what);
  throw base::FileError(file_, what);
}

void Group::fail(const std::string&, const std::string& what) const { raise(what + hdf5_message()); }

hid_t Group::check(hid_t id, const std::string& file, const std::string& what) const {
  if (id < 0) fail(file, what);
  return id;
}

void Group::check(herr_t rc, const std::string& file, const std::string& what, int) const {
  if (rc < 0) fail(file, what);
}

std::string Group::where(const std::string& name) const {
  if (path_ == "/") return "/" + name;
  return path_ + "/" + name;
}

Group Group::create_group(const std::string& name) {
  hid_t g = check(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file_,
                  "cannot create group '" + where(name) + "'");
  return Group(Handle(g, H5Gclose), file_, where(name));
}

Group Group::group(const std::string& name) const {
  if (!exists(name)) raise("missing group '" + where(name) + "'");
  hid_t g = check(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), file_, "cannot open group '" + where(name) + "'");
  return Group(Handle(g, H5Gclose), file_, where(name), input_);
}

bool Group::exists(const std::string& name) const {
  const htri_t r = H5Lexists(id(), name.c_str(), H5P_DEFAULT);
  if (r < 0) fail(file_, "cannot look up '" + where(name) + "'");
  return r > 0;
}

std::vector<std::string> Group::children() const {
  H5G_info_t info;
  check(H5Gget_info(id(), &info), file_, "cannot list group '" + path_ + "'", 0);
  std::vector<std::string> out;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n = H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (n < 0) fail(file_, "cannot list group '" + path_ + "'");
    std::string name(static_cast<std::size_t>(n), '\0');
    H5Lget_name_by_idx(id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), static_cast<std::size_t>(n) + 1, H5P_DEFAULT);
    out.push_back(name);
  }
  return out;
}

template <class T>
void Group::write_numeric(const std::string& name, const T* data, const std::vector<hsize_t>& shape, hid_t type,
                          const std::string& units) {
  Handle space(check(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), file_,
                     "cannot create a dataspace for '" + where(name) + "'"),
               H5Sclose);
  hsize_t count = 1;
  for (hsize_t s : shape) count *= s;
  Handle plist(check(H5Pcreate(H5P_DATASET_CREATE), file_, "cannot create a property list"), H5Pclose);
  // Every non-empty array is chunked (the whole dataset up to 1 Mi elements a row block) and
  // carries HDF5's Fletcher-32 checksum per chunk, which every read checks; what is worth
  // compressing is compressed first, so the checksum covers the bytes on disk.
  if (count > 0) {
    std::vector<hsize_t> chunk = shape;
    hsize_t per_row = 1;
    for (std::size_t i = 1; i < chunk.size(); ++i) per_row *= std::max<hsize_t>(1, chunk[i]);
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(chunk[0], (1u << 20) / std::max<hsize_t>(1, per_row)));
    check(H5Pset_chunk(plist.get(), static_cast<int>(chunk.size()), chunk.data()), file_, "cannot set chunking", 0);
    if (count >= 4096) {
      check(H5Pset_shuffle(plist.get()), file_, "cannot set the shuffle filter", 0);
      check(H5Pset_deflate(plist.get(), 4), file_, "cannot set deflate compression", 0);
    }
    check(H5Pset_fletcher32(plist.get()), file_, "cannot set the Fletcher-32 checksum", 0);
  }
  Handle ds(check(H5Dcreate2(id(), name.c_str(), type, space.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT), file_,
                  "cannot create dataset '" + where(name) + "'"),
            H5Dclose);
  if (count > 0)
    check(H5Dwrite(ds.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file_, "cannot write dataset '" + where(name) + "'", 0);
  if (!units.empty()) set_attribute("units", units, name);
}

void Group::write(const std::string& name, std::span<const double> d, const std::string& units) {
  write_numeric(name, d.data(), {d.size()}, H5T_NATIVE_DOUBLE, units);
}
void Group::write(const std::string& name, std::span<const float> d, const std::string& units) {
  write_numeric(name, d.data(), {d.size()}, H5T_NATIVE_FLOAT, units);
}
void Group::write(const std::string& name, std::span<const std::int32_t> d, const std::string& units) {
  write_numeric(name, d.data(), {d.size()}, H5T_NATIVE_INT32, units);
}
void Group::write(const std::string& name, std::span<const std::int64_t> d, const std::string& units) {
  write_numeric(name, d.data(), {d.size()}, H5T_NATIVE_INT64, units);
}
void Group::write(const std::string& name, std::span<const std::uint8_t> d, const std::string& units) {
  write_numeric(name, d.data(), {d.size()}, H5T_NATIVE_UINT8, units);
}
void Group::write(const std::string& name, const Eigen::MatrixXd& m, const std::string& units) {
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = m;
  write_numeric(name, rm.data(), {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())}, H5T_NATIVE_DOUBLE, units);
}
void Group::write(const std::string& name, const Eigen::MatrixXf& m, const std::string& units) {
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = m;
  write_numeric(name, rm.data(), {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())}, H5T_NATIVE_FLOAT, units);
}

void Group::write_string(const std::string& name, const std::string& text) {
  Handle type = string_type(file_);
  Handle space(check(H5Screate(H5S_SCALAR), file_, "cannot create a dataspace"), H5Sclose);
  Handle ds(check(H5Dcreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file_,
                  "cannot create dataset '" + where(name) + "'"),
            H5Dclose);
  const char* p = text.c_str();
  check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), file_, "cannot write '" + where(name) + "'", 0);
}

void Group::write_strings(const std::string& name, const std::vector<std::string>& texts) {
  Handle type = string_type(file_);
  const hsize_t n = texts.size();
  Handle space(check(H5Screate_simple(1, &n, nullptr), file_, "cannot create a dataspace"), H5Sclose);
  Handle ds(check(H5Dcreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file_,
                  "cannot create dataset '" + where(name) + "'"),
            H5Dclose);
  std::vector<const char*> ptrs;
  for (const auto& t : texts) ptrs.push_back(t.c_str());
  if (n > 0)
    check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), file_,
          "cannot write '" + where(name) + "'", 0);
}

std::vector<hsize_t> Group::shape(const std::string& name) const {
  if (!exists(name)) raise("missing dataset '" + where(name) + "'");
  Handle ds(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), file_, "cannot open dataset '" + where(name) + "'"), H5Dclose);
  Handle space(check(H5Dget_space(ds.get()), file_, "cannot get the dataspace of '" + where(name) + "'"), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(file_, "cannot get the rank of '" + where(name) + "'");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

template <class T>
std::vector<T> Group::read_numeric(const std::string& name, hid_t type, H5T_class_t type_class,
                                   std::vector<hsize_t>* shape_out) const {
  if (!exists(name)) raise("missing dataset '" + where(name) + "'");
  Handle ds(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), file_, "cannot open dataset '" + where(name) + "'"), H5Dclose);
  Handle ftype(check(H5Dget_type(ds.get()), file_, "cannot get the type of '" + where(name) + "'"), H5Tclose);
  const H5T_class_t cls = H5Tget_class(ftype.get());
  if (cls != type_class)
    raise("dataset '" + where(name) + "' holds " + class_name(cls) + " values, expected " + class_name(type_class));
  const std::vector<hsize_t> dims = shape(name);
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  std::vector<T> out(count);
  if (count > 0)
    check(H5Dread(ds.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), file_, "cannot read dataset '" + where(name) + "'", 0);
  if (shape_out) *shape_out = dims;
  return out;
}

std::vector<double> Group::read_doubles(const std::string& name) const {
  return read_numeric<double>(name, H5T_NATIVE_DOUBLE, H5T_FLOAT, nullptr);
}
std::vector<float> Group::read_floats(const std::string& name) const {
  return read_numeric<float>(name, H5T_NATIVE_FLOAT, H5T_FLOAT, nullptr);
}
std::vector<std::int32_t> Group::read_int32(const std::string& name) const {
  return read_numeric<std::int32_t>(name, H5T_NATIVE_INT32, H5T_INTEGER, nullptr);
}
std::vector<std::int64_t> Group::read_int64(const std::string& name) const {
  return read_numeric<std::int64_t>(name, H5T_NATIVE_INT64, H5T_INTEGER, nullptr);
}
std::vector<std::uint8_t> Group::read_uint8(const std::string& name) const {
  return read_numeric<std::uint8_t>(name, H5T_NATIVE_UINT8, H5T_INTEGER, nullptr);
}

Eigen::MatrixXd Group::read_matrix(const std::string& name) const {
  std::vector<hsize_t> dims;
  std::vector<double> v = read_numeric<double>(name, H5T_NATIVE_DOUBLE, H5T_FLOAT, &dims);
  if (dims.size() != 2) raise("dataset '" + where(name) + "' is not 2-D");
  using RM = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<RM>(v.data(), static_cast<Eigen::Index>(dims[0]), static_cast<Eigen::Index>(dims[1]));
}

Eigen::MatrixXf Group::read_matrix_float(const std::string& name) const {
  std::vector<hsize_t> dims;
  std::vector<float> v = read_numeric<float>(name, H5T_NATIVE_FLOAT, H5T_FLOAT, &dims);
  if (dims.size() != 2) raise("dataset '" + where(name) + "' is not 2-D");
  using RM = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<RM>(v.data(), static_cast<Eigen::Index>(dims[0]), static_cast<Eigen::Index>(dims[1]));
}

std::vector<std::string> Group::read_strings(const std::string& name) const {
  if (!exists(name)) raise("missing dataset '" + where(name) + "'");
  Handle ds(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), file_, "cannot open dataset '" + where(name) + "'"), H5Dclose);
  Handle ftype(check(H5Dget_type(ds.get()), file_, "cannot get the type of '" + where(name) + "'"), H5Tclose);
  if (H5Tget_class(ftype.get()) != H5T_STRING || H5Tis_variable_str(ftype.get()) <= 0)
    raise("dataset '" + where(name) + "' does not hold variable-length strings");
  Handle space(check(H5Dget_space(ds.get()), file_, "cannot get a dataspace"), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) fail(file_, "cannot count '" + where(name) + "'");
  std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
  Handle type = string_type(file_);
  if (n > 0)
    check(H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), file_, "cannot read '" + where(name) + "'", 0);
  std::vector<std::string> out;
  for (char* p : ptrs) out.emplace_back(p ? p : "");
  if (n > 0) H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, ptrs.data());
  return out;
}

std::string Group::read_string(const std::string& name) const {
  std::vector<std::string> v = read_strings(name);
  if (v.size() != 1) raise("dataset '" + where(name) + "' is not a single string");
  return v.front();
}

// --- Attributes --------------------------------------------------------------------------------

Handle Group::open_object(const std::string& object) const {
  if (object.empty()) {
    hid_t self = check(H5Oopen(id(), ".", H5P_DEFAULT), file_, "cannot open '" + path_ + "'");
    return Handle(self, H5Oclose);
  }
  if (!exists(object)) raise("missing object '" + where(object) + "'");
  return Handle(check(H5Oopen(id(), object.c_str(), H5P_DEFAULT), file_, "cannot open '" + where(object) + "'"), H5Oclose);
}

namespace {

Handle create_attribute(hid_t obj, const std::string& attr, hid_t type, hid_t space, const std::string& file,
                        const std::string& where) {
  if (H5Aexists(obj, attr.c_str()) > 0) check(H5Adelete(obj, attr.c_str()), file, "cannot replace attribute '" + attr + "' of '" + where + "'", 0);
  return Handle(check(H5Acreate2(obj, attr.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), file,
                      "cannot create attribute '" + attr + "' of '" + where + "'"),
                H5Aclose);
}

}  // namespace

void Group::set_attribute(const std::string& attr, double value, const std::string& object) {
  set_attribute(attr, std::span<const double>(&value, 1), object);
  // A one-element array reads back as a scalar through attribute_double().
}

void Group::set_attribute(const std::string& attr, std::int64_t value, const std::string& object) {
  Handle obj = open_object(object);
  Handle space(check(H5Screate(H5S_SCALAR), file_, "cannot create a dataspace"), H5Sclose);
  Handle a = create_attribute(obj.get(), attr, H5T_NATIVE_INT64, space.get(), file_, where(object));
  check(H5Awrite(a.get(), H5T_NATIVE_INT64, &value), file_, "cannot write attribute '" + attr + "'", 0);
}

void Group::set_attribute(const std::string& attr, const std::string& value, const std::string& object) {
  Handle obj = open_object(object);
  Handle type = string_type(file_);
  Handle space(check(H5Screate(H5S_SCALAR), file_, "cannot create a dataspace"), H5Sclose);
  Handle a = create_attribute(obj.get(), attr, type.get(), space.get(), file_, where(object));
  const char* p = value.c_str();
  check(H5Awrite(a.get(), type.get(), &p), file_, "cannot write attribute '" + attr + "'", 0);
}

void Group::set_attribute(const std::string& attr, std::span<const double> values, const std::string& object) {
  Handle obj = open_object(object);
  const hsize_t n = values.size();
  Handle space(check(H5Screate_simple(1, &n, nullptr), file_, "cannot create a dataspace"), H5Sclose);
  Handle a = create_attribute(obj.get(), attr, H5T_NATIVE_DOUBLE, space.get(), file_, where(object));
  check(H5Awrite(a.get(), H5T_NATIVE_DOUBLE, values.data()), file_, "cannot write attribute '" + attr + "'", 0);
}

void Group::set_attribute(const std::string& attr, const std::vector<std::string>& values, const std::string& object) {
  Handle obj = open_object(object);
  Handle type = string_type(file_);
  const hsize_t n = values.size();
  Handle space(check(H5Screate_simple(1, &n, nullptr), file_, "cannot create a dataspace"), H5Sclose);
  Handle a = create_attribute(obj.get(), attr, type.get(), space.get(), file_, where(object));
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  check(H5Awrite(a.get(), type.get(), ptrs.data()), file_, "cannot write attribute '" + attr + "'", 0);
}

bool Group::has_attribute(const std::string& attr, const std::string& object) const {
  Handle obj = open_object(object);
  const htri_t r = H5Aexists(obj.get(), attr.c_str());
  if (r < 0) fail(file_, "cannot look up attribute '" + attr + "'");
  return r > 0;
}

namespace {

struct OpenedAttribute {
  Handle attr;
  Handle type;
  Handle space;
  hssize_t count = 0;
};

OpenedAttribute open_attribute(hid_t obj, const std::string& attr, const std::string& file, const std::string& where) {
  if (H5Aexists(obj, attr.c_str()) <= 0) throw base::BadFile(file, "missing attribute '" + attr + "' of '" + where + "'");
  OpenedAttribute o;
  o.attr = Handle(check(H5Aopen(obj, attr.c_str(), H5P_DEFAULT), file, "cannot open attribute '" + attr + "'"), H5Aclose);
  o.type = Handle(check(H5Aget_type(o.attr.get()), file, "cannot get the type of attribute '" + attr + "'"), H5Tclose);
  o.space = Handle(check(H5Aget_space(o.attr.get()), file, "cannot get the dataspace of attribute '" + attr + "'"), H5Sclose);
  o.count = H5Sget_simple_extent_npoints(o.space.get());
  return o;
}

}  // namespace

std::vector<double> Group::attribute_doubles(const std::string& attr, const std::string& object) const {
  Handle obj = open_object(object);
  OpenedAttribute a = open_attribute(obj.get(), attr, file_, where(object));
  const H5T_class_t cls = H5Tget_class(a.type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    raise("attribute '" + attr + "' of '" + where(object) + "' is not numeric");
  std::vector<double> out(static_cast<std::size_t>(a.count));
  if (a.count > 0) check(H5Aread(a.attr.get(), H5T_NATIVE_DOUBLE, out.data()), file_, "cannot read attribute '" + attr + "'", 0);
  return out;
}

double Group::attribute_double(const std::string& attr, const std::string& object) const {
  const std::vector<double> v = attribute_doubles(attr, object);
  if (v.size() != 1) raise("attribute '" + attr + "' of '" + where(object) + "' is not a single number");
  return v.front();
}

std::int64_t Group::attribute_int(const std::string& attr, const std::string& object) const {
  Handle obj = open_object(object);
  OpenedAttribute a = open_attribute(obj.get(), attr, file_, where(object));
  if (H5Tget_class(a.type.get()) != H5T_INTEGER || a.count != 1)
    raise("attribute '" + attr + "' of '" + where(object) + "' is not a single integer");
  std::int64_t v = 0;
  check(H5Aread(a.attr.get(), H5T_NATIVE_INT64, &v), file_, "cannot read attribute '" + attr + "'", 0);
  return v;
}

std::vector<std::string> Group::attribute_strings(const std::string& attr, const std::string& object) const {
  Handle obj = open_object(object);
  OpenedAttribute a = open_attribute(obj.get(), attr, file_, where(object));
  if (H5Tget_class(a.type.get()) != H5T_STRING || H5Tis_variable_str(a.type.get()) <= 0)
    raise("attribute '" + attr + "' of '" + where(object) + "' is not a variable-length string");
  std::vector<char*> ptrs(static_cast<std::size_t>(a.count), nullptr);
  Handle type = string_type(file_);
  if (a.count > 0) check(H5Aread(a.attr.get(), type.get(), ptrs.data()), file_, "cannot read attribute '" + attr + "'", 0);
  std::vector<std::string> out;
  for (char* p : ptrs) out.emplace_back(p ? p : "");
  if (a.count > 0) H5Dvlen_reclaim(type.get(), a.space.get(), H5P_DEFAULT, ptrs.data());
  return out;
}

std::string Group::attribute_string(const std::string& attr, const std::string& object) const {
  const std::vector<std::string> v = attribute_strings(attr, object);
  if (v.size() != 1) raise("attribute '" + attr + "' of '" + where(object) + "' is not a single string");
  return v.front();
}

// --- Time series -------------------------------------------------------------------------------

TimeSeries Group::create_time_series(const std::string& name, const std::vector<std::string>& columns,
                                     const std::vector<std::string>& units, hsize_t chunk_rows) {
  OVERTAKE_CHECK(!columns.empty() && units.size() == columns.size(), "a time series needs one unit per column");
  const hsize_t dims[2] = {0, columns.size()};
  const hsize_t maxdims[2] = {H5S_UNLIMITED, columns.size()};
  Handle space(check(H5Screate_simple(2, dims, maxdims), file_, "cannot create a dataspace"), H5Sclose);
  Handle plist(check(H5Pcreate(H5P_DATASET_CREATE), file_, "cannot create a property list"), H5Pclose);
  const hsize_t chunk[2] = {chunk_rows, columns.size()};
  check(H5Pset_chunk(plist.get(), 2, chunk), file_, "cannot set chunking", 0);
  check(H5Pset_shuffle(plist.get()), file_, "cannot set the shuffle filter", 0);
  check(H5Pset_deflate(plist.get(), 4), file_, "cannot set deflate compression", 0);
  check(H5Pset_fletcher32(plist.get()), file_, "cannot set the Fletcher-32 checksum", 0);
  Handle ds(check(H5Dcreate2(id(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT), file_,
                  "cannot create time series '" + where(name) + "'"),
            H5Dclose);
  set_attribute("columns", columns, name);
  set_attribute("units", units, name);
  return TimeSeries(std::move(ds), file_, where(name), columns.size(), 0, chunk_rows);
}

TimeSeries Group::open_time_series(const std::string& name) {
  const std::vector<hsize_t> dims = shape(name);
  if (dims.size() != 2) throw base::FileError(file_, "'" + where(name) + "' is not a time series (expected 2-D)");
  Handle ds(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), file_, "cannot open '" + where(name) + "'"), H5Dclose);
  return TimeSeries(std::move(ds), file_, where(name), dims[1], dims[0], 1024);
}

TimeSeries::TimeSeries(Handle dataset, std::string file, std::string path, std::size_t columns, hsize_t rows,
                       hsize_t chunk_rows)
    : dataset_(std::move(dataset)),
      file_(std::move(file)),
      path_(std::move(path)),
      columns_(columns),
      rows_written_(rows),
      chunk_rows_(chunk_rows) {
  buffer_.reserve(columns_ * chunk_rows_);
}

TimeSeries::~TimeSeries() {
  if (!dataset_.valid()) return;
  try {
    flush();
  } catch (const std::exception&) {
    // A destructor must not throw; the owner calls flush() where it needs to know.
  }
}

void TimeSeries::close() {
  if (!dataset_.valid()) return;
  flush();
  dataset_.close();
}

void TimeSeries::append(std::span<const double> row) {
  OVERTAKE_CHECK(dataset_.valid(), "append to a closed time series '" + path_ + "'");
  OVERTAKE_CHECK(row.size() == columns_, "time series '" + path_ + "': row has " + std::to_string(row.size()) +
                                             " values, expected " + std::to_string(columns_));
  buffer_.insert(buffer_.end(), row.begin(), row.end());
  if (buffered_rows() >= chunk_rows_) flush();
}

void TimeSeries::flush() {
  const hsize_t n = buffered_rows();
  if (n > 0) OVERTAKE_CHECK(dataset_.valid(), "flush of a closed time series '" + path_ + "'");
  if (n == 0) return;
  const hsize_t new_dims[2] = {rows_written_ + n, columns_};
  check(H5Dset_extent(dataset_.get(), new_dims), file_, "cannot extend time series '" + path_ + "'", 0);
  Handle fspace(check(H5Dget_space(dataset_.get()), file_, "cannot get a dataspace"), H5Sclose);
  const hsize_t start[2] = {rows_written_, 0};
  const hsize_t count[2] = {n, columns_};
  check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), file_, "cannot select rows", 0);
  Handle mspace(check(H5Screate_simple(2, count, nullptr), file_, "cannot create a dataspace"), H5Sclose);
  check(H5Dwrite(dataset_.get(), H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, buffer_.data()), file_,
        "cannot write rows of time series '" + path_ + "'", 0);
  rows_written_ += n;
  buffer_.clear();
}

// --- File --------------------------------------------------------------------------------------

File::File(Handle handle, std::filesystem::path final_path, std::filesystem::path temporary_path, bool writable)
    : Group(std::move(handle), final_path.string(), "/", !writable),
      final_path_(std::move(final_path)),
      temporary_path_(std::move(temporary_path)),
      writable_(writable) {}

File File::create(const std::filesystem::path& final_path, const FileIdentity& identity) {
  silence_hdf5_printing();
  if (!final_path.parent_path().empty()) {
    std::error_code ec;
    std::filesystem::create_directories(final_path.parent_path(), ec);
    if (ec) throw base::FileError(final_path.string(), "cannot create its folder: " + ec.message());
  }
  const std::filesystem::path tmp = temporary_path_for(final_path);
  const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) h5::fail(final_path.string(), "cannot create (temporary " + tmp.string() + ")");
  File file(Handle(f, H5Fclose), final_path, tmp, true);
  file.set_attribute("schema", identity.schema);
  file.set_attribute("schema_version", static_cast<std::int64_t>(identity.schema_version));
  file.set_attribute("build_version", std::string(build_version()));
  file.set_attribute("created_utc", utc_now());
  file.write_string("configuration", identity.configuration);
  return file;
}

File File::open_any(const std::filesystem::path& path) {
  silence_hdf5_printing();
  if (const std::string problem = base::input_file_problem(path, "HDF5 file"); !problem.empty())
    throw base::BadFile(path.string(), problem);
  const htri_t is_h5 = H5Fis_hdf5(path.c_str());
  if (is_h5 <= 0) throw base::BadFile(path.string(), "not an HDF5 file (corrupt or truncated?)");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw base::BadFile(path.string(), "cannot open (corrupt or truncated?)" + hdf5_message());
  return File(Handle(f, H5Fclose), path, path, false);
}

File File::open(const std::filesystem::path& path, const std::string& schema, int max_version) {
  File file = open_any(path);
  if (!file.has_attribute("schema") || !file.has_attribute("schema_version"))
    throw base::BadFile(path.string(), "has no 'schema'/'schema_version' attributes: not written by overtake (expected schema '" +
                                       schema + "')");
  const std::string found = file.schema();
  if (found != schema) throw base::BadFile(path.string(), "holds schema '" + found + "', expected '" + schema + "'");
  const int version = file.schema_version();
  if (version < 1 || version > max_version)
    throw base::BadFile(path.string(), "schema '" + schema + "' version " + std::to_string(version) +
                                       " is not supported (this build reads versions 1 to " + std::to_string(max_version) + ")");
  return file;
}

namespace {

struct Verification {
  std::string failure;
};

// Reads one numeric dataset along its first axis, at most 16 MiB at a time.
herr_t verify_dataset(hid_t location, const char* name, const H5O_info_t* info, void* data) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  auto* v = static_cast<Verification*>(data);
  Handle d(H5Dopen2(location, name, H5P_DEFAULT), H5Dclose);
  if (!d.valid()) {
    v->failure = std::string("'") + name + "' cannot be opened";
    return 1;
  }
  Handle type(H5Dget_type(d.get()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) return 0;
  Handle native(H5Tget_native_type(type.get(), H5T_DIR_DEFAULT), H5Tclose);
  Handle space(H5Dget_space(d.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank <= 0) return 0;
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  hsize_t per_row = H5Tget_size(native.get());
  for (std::size_t k = 1; k < dims.size(); ++k) per_row *= dims[k];
  const hsize_t rows_per_slab = std::max<hsize_t>(1, (16u << 20) / std::max<hsize_t>(1, per_row));
  std::vector<unsigned char> buffer;
  for (hsize_t row = 0; row < dims[0]; row += rows_per_slab) {
    std::vector<hsize_t> start(dims.size(), 0), count = dims;
    start[0] = row;
    count[0] = std::min(rows_per_slab, dims[0] - row);
    buffer.resize(static_cast<std::size_t>(count[0] * per_row));
    if (buffer.empty()) continue;
    Handle memory(H5Screate_simple(rank, count.data(), nullptr), H5Sclose);
    if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0 ||
        H5Dread(d.get(), native.get(), memory.get(), space.get(), H5P_DEFAULT, buffer.data()) < 0) {
      v->failure = std::string("array '/") + name + "' does not read back" + hdf5_message();
      return 1;
    }
  }
  return 0;
}

}  // namespace

void File::verify_arrays() const {
  Verification v;
  const herr_t rc = H5Ovisit(id(), H5_INDEX_NAME, H5_ITER_INC, verify_dataset, &v);
  H5Eclear2(H5E_DEFAULT);
  if (!v.failure.empty()) throw base::BadFile(file_, v.failure);
  if (rc < 0) throw base::BadFile(file_, "its objects cannot be listed (corrupt or truncated?)");
}

File::~File() {
  if (!writable_ || committed_ || !handle_.valid()) return;
  handle_.close();
  std::error_code ec;
  std::filesystem::remove(temporary_path_, ec);
}

void File::flush() {
  OVERTAKE_CHECK(writable_ && !committed_, "flush of a file that is not open for writing");
  check(H5Fflush(id(), H5F_SCOPE_GLOBAL), file_, "cannot flush", 0);
}

void File::commit() {
  OVERTAKE_CHECK(writable_ && !committed_, "commit of a file that is not open for writing");
  flush();
  // Every object opened through this file must be closed before the file is really closed.
  const ssize_t open_objects = H5Fget_obj_count(id(), H5F_OBJ_DATASET | H5F_OBJ_GROUP | H5F_OBJ_ATTR | H5F_OBJ_DATATYPE);
  if (open_objects > 0)
    throw base::FileError(file_, "cannot commit: " + std::to_string(open_objects) + " HDF5 objects are still open (close time series and groups first)");
  handle_.close();
  committed_ = true;  // from here the temporary is commit_temporary's: renamed, or removed on failure
  commit_temporary(temporary_path_, final_path_);
}

}  // namespace overtake::io::h5
