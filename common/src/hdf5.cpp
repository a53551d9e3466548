#include "granvdw/hdf5.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "granvdw/error.hpp"

namespace granvdw::h5 {

Id& Id::operator=(Id&& o) noexcept {
  if (this != &o) {
    this->~Id();
    id_ = o.id_;
    o.id_ = -1;
  }
  return *this;
}

namespace {
herr_t close_any(hid_t id) {
  switch (H5Iget_type(id)) {
    case H5I_FILE: return H5Fclose(id);
    case H5I_GROUP: return H5Gclose(id);
    case H5I_DATASET: return H5Dclose(id);
    case H5I_DATASPACE: return H5Sclose(id);
    case H5I_DATATYPE: return H5Tclose(id);
    case H5I_ATTR: return H5Aclose(id);
    case H5I_GENPROP_LST: return H5Pclose(id);
    default: return 0;
  }
}
}  // namespace

// Unchecked: the error path. Writers close with close() to see the result.
Id::~Id() {
  if (id_ < 0) return;
  close_any(id_);
  id_ = -1;
}

void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void skip_exit_close() { H5dont_atexit(); }

namespace {
struct StackText {
  std::string os_error, innermost;
  long err_no = 0;
};
// The stack is walked from the innermost call outwards: the first entry is
// the one that met the failure, and the file driver's own entries carry the
// system's "errno = N, error message = '...'".
herr_t collect(unsigned n, const H5E_error2_t* e, void* data) {
  auto* out = static_cast<StackText*>(data);
  if (!e->desc) return 0;
  const std::string d = e->desc;
  if (n == 0) out->innermost = d;
  const auto at = d.find("error message = '");
  if (out->os_error.empty() && at != std::string::npos) {
    const auto begin = at + 17, end = d.find('\'', begin);
    out->os_error = d.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    const auto en = d.find("errno = ");
    if (en != std::string::npos) out->err_no = std::strtol(d.c_str() + en + 8, nullptr, 10);
  }
  return 0;
}
StackText stack_text() {
  StackText t;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect, &t);
  H5Eclear2(H5E_DEFAULT);
  return t;
}
}  // namespace

std::string error_reason() {
  const StackText t = stack_text();
  if (!t.os_error.empty()) return t.os_error;
  return t.innermost.empty() ? "HDF5 error" : t.innermost;
}

bool held_by_another_process(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // also drops the lock if we got it
  return held;
}

std::string open_failure(const std::string& path) {
  const std::string why = error_reason();
  if (held_by_another_process(path))
    return "is locked by a running program (HDF5 file lock), e.g. a granvdw-sim still writing it; a reader can "
           "read it anyway with HDF5_USE_FILE_LOCKING=FALSE";
  return why;
}

Id open_readonly(const std::string& path, std::string* reason) {
  Id f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (f.valid()) return f;
  if (reason) *reason = last_error();
  // A SWMR reader retries metadata that fails its checksum (100 times by
  // default, sleeping longer each time): a corrupt file would hang it. A few
  // tries still catch a chunk index the writer is updating at that moment.
  Id fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_metadata_read_attempts(fapl, 3);
  return Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, fapl));
}

void close(Id& id, const std::string& where) {
  if (!id.valid()) return;
  if (close_any(id.release()) < 0) fail(where, "cannot close: " + error_reason());
}

bool exists(hid_t loc, const std::string& path) {
  std::string partial;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    const std::size_t next = path.find('/', pos + 1);
    partial = path.substr(0, next);
    if (!partial.empty() && partial != "/" && H5Lexists(loc, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    pos = next;
  }
  return true;
}

Id open_group(hid_t loc, const std::string& path, const std::string& file) {
  if (!exists(loc, path)) fail(file, "missing group " + path);
  Id g(H5Gopen2(loc, path.c_str(), H5P_DEFAULT));
  if (!g.valid()) fail(file, "cannot open group " + path);
  return g;
}

Id create_group(hid_t loc, const std::string& path) {
  Id lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl, 1);
  Id g(H5Gcreate2(loc, path.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT));
  if (!g.valid()) fail(path, "cannot create HDF5 group: " + error_reason());
  return g;
}

Id open_dataset(hid_t loc, const std::string& path, const std::string& file) {
  if (!exists(loc, path)) fail(file, "missing dataset " + path);
  Id d(H5Dopen2(loc, path.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail(file, "cannot open dataset " + path);
  return d;
}

namespace {
Id fixed_string_type(std::size_t len) {
  Id t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t, len == 0 ? 1 : len);
  H5Tset_strpad(t, H5T_STR_NULLPAD);
  H5Tset_cset(t, H5T_CSET_ASCII);
  return t;
}
void replace_attr(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) > 0 && H5Adelete(obj, name.c_str()) < 0)
    fail(name, "cannot replace attribute: " + error_reason());
}
}  // namespace

void write_attr(hid_t obj, const std::string& name, const std::string& value) {
  replace_attr(obj, name);
  Id t = fixed_string_type(value.size());
  Id s(H5Screate(H5S_SCALAR));
  Id a(H5Acreate2(obj, name.c_str(), t, s, H5P_DEFAULT, H5P_DEFAULT));
  if (!a.valid() || H5Awrite(a, t, value.c_str()) < 0) fail(name, "cannot write attribute: " + error_reason());
}

void write_attr(hid_t obj, const std::string& name, const std::vector<std::string>& values) {
  replace_attr(obj, name);
  std::size_t len = 1;
  for (auto& v : values) len = std::max(len, v.size());
  std::string buf(len * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) buf.replace(i * len, values[i].size(), values[i]);
  Id t = fixed_string_type(len);
  hsize_t n = values.size();
  Id s(H5Screate_simple(1, &n, nullptr));
  Id a(H5Acreate2(obj, name.c_str(), t, s, H5P_DEFAULT, H5P_DEFAULT));
  if (!a.valid() || H5Awrite(a, t, buf.data()) < 0) fail(name, "cannot write attribute: " + error_reason());
}

void write_attr(hid_t obj, const std::string& name, double value) {
  replace_attr(obj, name);
  Id s(H5Screate(H5S_SCALAR));
  Id a(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, s, H5P_DEFAULT, H5P_DEFAULT));
  if (!a.valid() || H5Awrite(a, H5T_NATIVE_DOUBLE, &value) < 0) fail(name, "cannot write attribute: " + error_reason());
}

void write_attr(hid_t obj, const std::string& name, std::int64_t value) {
  replace_attr(obj, name);
  Id s(H5Screate(H5S_SCALAR));
  Id a(H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT64, s, H5P_DEFAULT, H5P_DEFAULT));
  if (!a.valid() || H5Awrite(a, H5T_NATIVE_INT64, &value) < 0) fail(name, "cannot write attribute: " + error_reason());
}

void write_attr(hid_t obj, const std::string& name, const std::vector<int>& values) {
  replace_attr(obj, name);
  hsize_t n = values.size();
  Id s(H5Screate_simple(1, &n, nullptr));
  Id a(H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT32, s, H5P_DEFAULT, H5P_DEFAULT));
  if (!a.valid() || H5Awrite(a, H5T_NATIVE_INT, values.data()) < 0) fail(name, "cannot write attribute: " + error_reason());
}

bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

namespace {

[[noreturn]] void attr_fail(const std::string& where, const std::string& name, const std::string& what) {
  fail(where.empty() ? std::string("HDF5") : where, "attribute '" + name + "' " + what);
}

// Trailing padding of a fixed-length string (NUL or space, whatever the pad).
std::string unpadded(const char* p, std::size_t len) {
  std::string s(p, len);
  const std::size_t nul = s.find('\0');
  if (nul != std::string::npos) s.resize(nul);
  s.erase(s.find_last_not_of(' ') + 1);
  return s;
}

}  // namespace

std::vector<std::string> read_attr_strings(hid_t obj, const std::string& name, const std::string& where) {
  Id a(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
  if (!a.valid()) attr_fail(where, name, "cannot be opened: " + last_error());
  Id ft(H5Aget_type(a));
  if (H5Tget_class(ft) != H5T_STRING) attr_fail(where, name, "is not a string");
  Id space(H5Aget_space(a));
  if (H5Sget_simple_extent_type(space) == H5S_NULL) return {};
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) attr_fail(where, name, "has an unreadable dataspace");
  // The memory type keeps the file's character set (ASCII or UTF-8): HDF5
  // refuses to convert between the two, and h5py writes UTF-8.
  const H5T_cset_t cset = H5Tget_cset(ft);
  std::vector<std::string> out;
  if (H5Tis_variable_str(ft) > 0) {
    Id mt(H5Tcopy(H5T_C_S1));
    H5Tset_size(mt, H5T_VARIABLE);
    H5Tset_cset(mt, cset);
    std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
    const herr_t status = H5Aread(a, mt, ptrs.data());
    if (status >= 0)
      for (auto* p : ptrs) out.emplace_back(p ? p : "");
    if (status >= 0) H5Dvlen_reclaim(mt, space, H5P_DEFAULT, ptrs.data());
    if (status < 0) attr_fail(where, name, "cannot be read: " + last_error());
  } else {
    const std::size_t len = H5Tget_size(ft);
    if (len == 0) attr_fail(where, name, "has a string type of size 0");
    std::string buf(len * static_cast<std::size_t>(n), '\0');
    Id mt(H5Tcopy(H5T_C_S1));
    H5Tset_size(mt, len);
    H5Tset_strpad(mt, H5T_STR_NULLPAD);  // NULLTERM would drop the last character
    H5Tset_cset(mt, cset);
    if (!buf.empty() && H5Aread(a, mt, buf.data()) < 0) attr_fail(where, name, "cannot be read: " + last_error());
    for (hssize_t i = 0; i < n; ++i) out.push_back(unpadded(buf.data() + i * len, len));
  }
  return out;
}

std::string read_attr_string(hid_t obj, const std::string& name, const std::string& where) {
  auto v = read_attr_strings(obj, name, where);
  if (v.size() != 1) attr_fail(where, name, "holds " + std::to_string(v.size()) + " strings, expected one");
  return v.front();
}

double read_attr_double(hid_t obj, const std::string& name, const std::string& where) {
  Id a(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
  if (!a.valid()) attr_fail(where, name, "cannot be opened: " + last_error());
  Id ft(H5Aget_type(a));
  const H5T_class_t c = H5Tget_class(ft);
  if (c != H5T_FLOAT && c != H5T_INTEGER) attr_fail(where, name, "is not numeric");
  Id space(H5Aget_space(a));
  if (H5Sget_simple_extent_npoints(space) != 1) attr_fail(where, name, "is not a single number");
  double v = 0;
  if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) attr_fail(where, name, "cannot be read: " + last_error());
  return v;
}

namespace {
herr_t collect_error(unsigned, const H5E_error2_t* e, void* data) {
  auto* out = static_cast<std::vector<std::string>*>(data);
  if (e->desc && *e->desc) out->emplace_back(e->desc);
  return 0;
}
}  // namespace

std::string last_error() {
  std::vector<std::string> msgs;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_error, &msgs);
  // The innermost entry that carries a system error says why; else the
  // innermost entry at all.
  for (auto it = msgs.rbegin(); it != msgs.rend(); ++it)
    if (it->find("errno") != std::string::npos) return *it;
  return msgs.empty() ? std::string("no reason given by HDF5") : msgs.back();
}

void require_numeric(hid_t dset, const std::string& where) {
  Id type(H5Dget_type(dset));
  const H5T_class_t c = H5Tget_class(type);
  if (c != H5T_FLOAT && c != H5T_INTEGER) fail(where, "is not a numeric dataset");
  Id dcpl(H5Dget_create_plist(dset));
  const int filters = dcpl.valid() ? H5Pget_nfilters(dcpl) : 0;
  for (int k = 0; k < filters; ++k) {
    unsigned flags = 0;
    std::size_t nvalues = 0;
    char name[128] = "";
    const H5Z_filter_t id = H5Pget_filter2(dcpl, static_cast<unsigned>(k), &flags, &nvalues, nullptr,
                                           sizeof name, name, nullptr);
    if (id < 0) fail(where, "has an unreadable filter pipeline");
    if (H5Zfilter_avail(id) <= 0)
      fail(where, "is compressed with HDF5 filter " + std::to_string(id) +
                      (*name ? std::string(" (") + name + ")" : "") +
                      ", which this HDF5 library does not have; rewrite the file without it (e.g. h5repack -f NONE "
                      "in.h5 out.h5, run where the filter is installed) or with gzip");
  }
}

std::vector<hsize_t> shape(hid_t dset) {
  Id s(H5Dget_space(dset));
  const int rank = H5Sget_simple_extent_ndims(s);
  std::vector<hsize_t> dims(std::max(rank, 0));
  if (rank > 0) H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  return dims;
}

void write_string_dataset(hid_t loc, const std::string& name, const std::string& text) {
  Id t = fixed_string_type(text.size());
  Id s(H5Screate(H5S_SCALAR));
  Id d(H5Dcreate2(loc, name.c_str(), t, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!d.valid() || H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()) < 0)
    fail(name, "cannot write string dataset: " + error_reason());
  close(d, name);
}

std::string read_string_dataset(hid_t loc, const std::string& name, const std::string& file) {
  Id d = open_dataset(loc, name, file);
  const std::string where = file + ": " + name;
  Id ft(H5Dget_type(d));
  if (H5Tget_class(ft) != H5T_STRING) fail(where, "is not a string dataset");
  Id space(H5Dget_space(d));
  if (H5Sget_simple_extent_npoints(space) != 1) fail(where, "must hold exactly one string");
  Id mt(H5Tcopy(H5T_C_S1));
  H5Tset_cset(mt, H5Tget_cset(ft));  // as in read_attr_strings: no ASCII <-> UTF-8 conversion
  if (H5Tis_variable_str(ft) > 0) {
    H5Tset_size(mt, H5T_VARIABLE);
    char* p = nullptr;
    if (H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) < 0) fail(where, "cannot read: " + last_error());
    std::string s = p ? p : "";
    H5Dvlen_reclaim(mt, space, H5P_DEFAULT, &p);
    return s;
  }
  std::string buf(H5Tget_size(ft), '\0');
  if (buf.empty()) return buf;
  H5Tset_size(mt, buf.size());
  H5Tset_strpad(mt, H5T_STR_NULLPAD);
  if (H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0) fail(where, "cannot read: " + last_error());
  buf.erase(buf.find_last_not_of('\0') + 1);
  return buf;
}

void write_array(hid_t loc, const std::string& name, const std::vector<double>& v,
                 const std::vector<hsize_t>& dims) {
  Id s(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  Id d(H5Dcreate2(loc, name.c_str(), H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!d.valid() || H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(name, "cannot write dataset: " + error_reason());
  close(d, name);
}

std::vector<double> read_array(hid_t loc, const std::string& name, const std::string& file) {
  Id d = open_dataset(loc, name, file);
  require_numeric(d, file + ": " + name);
  hsize_t n = 1;
  for (auto e : shape(d)) n *= e;
  std::vector<double> v(n);
  if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(file, "cannot read " + name + ": " + last_error());
  return v;
}

void write_array(hid_t loc, const std::string& name, const std::vector<std::uint32_t>& v) {
  const hsize_t n = v.size();
  Id s(H5Screate_simple(1, &n, nullptr));
  Id d(H5Dcreate2(loc, name.c_str(), H5T_STD_U32LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!d.valid() || H5Dwrite(d, H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(name, "cannot write dataset: " + error_reason());
  close(d, name);
}

std::vector<std::uint32_t> read_array_u32(hid_t loc, const std::string& name, const std::string& file) {
  Id d = open_dataset(loc, name, file);
  require_numeric(d, file + ": " + name);
  hsize_t n = 1;
  for (auto e : shape(d)) n *= e;
  std::vector<std::uint32_t> v(n);
  if (H5Dread(d, H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) fail(file, "cannot read " + name);
  return v;
}

}  // namespace granvdw::h5
