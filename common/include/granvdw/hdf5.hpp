#pragma once
// Thin RAII and helper layer over the HDF5 C API, shared by the H5MD writer,
// the reader, checkpoints and the analyzer's output.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace granvdw::h5 {

// Owns one HDF5 identifier; closes it with the matching H5*close.
class Id {
 public:
  Id() = default;
  explicit Id(hid_t id) : id_(id) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id(Id&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept;
  ~Id();
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }
  hid_t release() {  // the caller closes it
    const hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  hid_t id_ = -1;
};

// Quiet the library's own error stack printing; we report errors ourselves.
void silence_errors();
// Before any other HDF5 call: no library shutdown at exit. After a failed
// write (disk full) HDF5 1.10 keeps a half-closed file that its exit-time
// close dereferences and crashes on; files are closed explicitly instead.
void skip_exit_close();

// Why the last HDF5 call failed: the system's message where the file driver
// recorded one ("No space left on device"), else the innermost HDF5 entry.
// Clears the error stack.
std::string error_reason();
// Whether another process holds the file's lock (flock, as HDF5 takes it).
bool held_by_another_process(const std::string& path);
// The reason to report when H5Fopen/H5Fcreate of `path` failed: the lock
// held by another program (with the HDF5_USE_FILE_LOCKING hint), or error_reason().
std::string open_failure(const std::string& path);
// Opens `path` read-only; a file being written in SWMR mode (a running
// granvdw-sim, or one killed) is opened as a SWMR reader instead. Invalid
// on failure, with the plain open's reason in *reason.
Id open_readonly(const std::string& path, std::string* reason = nullptr);
// H5*close with its result checked; throws "where: cannot close: reason".
// Closing a dataset writes its cached chunks: where a full disk shows.
void close(Id& id, const std::string& where);

bool exists(hid_t loc, const std::string& path);  // every link on the path
Id open_group(hid_t loc, const std::string& path, const std::string& file);
Id create_group(hid_t loc, const std::string& path);  // intermediate groups too
Id open_dataset(hid_t loc, const std::string& path, const std::string& file);

// Fixed-length ASCII strings, as H5MD requires.
void write_attr(hid_t obj, const std::string& name, const std::string& value);
void write_attr(hid_t obj, const std::string& name, const std::vector<std::string>& values);
void write_attr(hid_t obj, const std::string& name, double value);
void write_attr(hid_t obj, const std::string& name, std::int64_t value);
void write_attr(hid_t obj, const std::string& name, const std::vector<int>& values);
bool has_attr(hid_t obj, const std::string& name);
// Strings as HDF5 stores them: fixed or variable length, ASCII or UTF-8,
// scalar or array (a null dataspace gives none). Errors name `where` (the
// file and object holding the attribute) and the attribute.
std::vector<std::string> read_attr_strings(hid_t obj, const std::string& name, const std::string& where = {});
std::string read_attr_string(hid_t obj, const std::string& name, const std::string& where = {});  // exactly one
double read_attr_double(hid_t obj, const std::string& name, const std::string& where = {});

// The reason of the last failed HDF5 call from its error stack (the entry
// with a system errno when there is one), e.g. "unable to lock file, errno =
// 11, ...".
std::string last_error();
// Throws naming `where` unless the dataset holds numbers and every filter of
// its pipeline (compression) is available in this HDF5 library.
void require_numeric(hid_t dset, const std::string& where);

std::vector<hsize_t> shape(hid_t dset);

// Scalar string dataset (used for the resolved configuration text).
void write_string_dataset(hid_t loc, const std::string& name, const std::string& text);
std::string read_string_dataset(hid_t loc, const std::string& name, const std::string& file);

// Contiguous (uncompressed) float64 dataset written whole; for checkpoints.
void write_array(hid_t loc, const std::string& name, const std::vector<double>& v,
                 const std::vector<hsize_t>& dims);
std::vector<double> read_array(hid_t loc, const std::string& name, const std::string& file);
void write_array(hid_t loc, const std::string& name, const std::vector<std::uint32_t>& v);
std::vector<std::uint32_t> read_array_u32(hid_t loc, const std::string& name, const std::string& file);

}  // namespace granvdw::h5
