#pragma once
// The HDF5 file of granvdw-analyze observables: datasets addressed by path
// (groups above them are created), each with a `unit` attribute ("1" when
// dimensionless, fixed-length ASCII as in H5MD) and a `description`.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "granvdw/hdf5.hpp"
#include "granvdw/output_file.hpp"
#include "io/table.hpp"

namespace granvdw::io {

class ResultsFile {
 public:
  // Writes to a temporary file beside `path` (see OutputFile), renamed over
  // it by close(); destroyed unclosed, `path` stays as it was.
  explicit ResultsFile(const std::string& path);

  const std::string& path() const { return path_; }

  // `shape` empty: one-dimensional of the data's length; otherwise its
  // product must equal that length (row-major).
  void write(const std::string& dataset, std::span<const double> data, const std::string& unit,
             const std::string& description, std::vector<hsize_t> shape = {});
  void write(const std::string& dataset, std::span<const std::int64_t> data, const std::string& unit,
             const std::string& description, std::vector<hsize_t> shape = {});
  void write_scalar(const std::string& dataset, double value, const std::string& unit,
                    const std::string& description);
  // Each column as group/<name>, integer columns as int64.
  void write(const std::string& group, const Table& table);

  // Attributes on a group ("/" for the root), created when missing.
  void attribute(const std::string& group, const std::string& name, const std::string& value);
  void attribute(const std::string& group, const std::string& name, double value);
  void attribute(const std::string& group, const std::string& name, std::int64_t value);

  // For a trajectory whose lengths carry no unit (reduced units): every unit
  // written from now on is "1", and the root says units = "reduced".
  void use_reduced_units();

  void close();  // flushes and renames over `path`; throws granvdw::Error on failure

 private:
  h5::Id dataset(const std::string& name, hid_t file_type, const std::vector<hsize_t>& shape,
                 const std::string& unit, const std::string& description);
  h5::Id group(const std::string& name);

  std::string path_;
  OutputFile output_;  // declared before file_: the file is closed before the temporary is removed
  h5::Id file_;
  bool reduced_ = false;
};

}  // namespace granvdw::io
