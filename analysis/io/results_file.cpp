#include "io/results_file.hpp"

#include "granvdw/error.hpp"

namespace granvdw::io {
namespace {

std::vector<hsize_t> checked_shape(std::vector<hsize_t> shape, std::size_t size, const std::string& where) {
  if (shape.empty()) return {size};
  hsize_t n = 1;
  for (hsize_t e : shape) n *= e;
  if (n != size) fail(where, "data of " + std::to_string(size) + " values for the given shape");
  return shape;
}

}  // namespace

ResultsFile::ResultsFile(const std::string& path) : path_(path), output_(path) {
  h5::silence_errors();
  file_ = h5::Id(H5Fcreate(output_.temp().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!file_.valid()) fail(path, "cannot create HDF5 file: " + h5::last_error());
}

h5::Id ResultsFile::group(const std::string& name) {
  if (name == "/" || name.empty()) return h5::Id(H5Gopen2(file_, "/", H5P_DEFAULT));
  if (h5::exists(file_, name)) return h5::open_group(file_, name, path_);
  return h5::create_group(file_, name);
}

h5::Id ResultsFile::dataset(const std::string& name, hid_t file_type, const std::vector<hsize_t>& shape,
                            const std::string& unit, const std::string& description) {
  h5::Id lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl, 1);
  h5::Id space(shape.empty() ? H5Screate(H5S_SCALAR)
                             : H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr));
  h5::Id d(H5Dcreate2(file_, name.c_str(), file_type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT));
  if (!d.valid()) fail(path_, "cannot create dataset " + name);
  h5::write_attr(d, "unit", reduced_ ? std::string("1") : unit);
  h5::write_attr(d, "description", description);
  return d;
}

void ResultsFile::write(const std::string& name, std::span<const double> data, const std::string& unit,
                        const std::string& description, std::vector<hsize_t> shape) {
  shape = checked_shape(std::move(shape), data.size(), path_ + ": " + name);
  h5::Id d = dataset(name, H5T_IEEE_F64LE, shape, unit, description);
  if (!data.empty() && H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    fail(path_, "cannot write dataset " + name);
}

void ResultsFile::write(const std::string& name, std::span<const std::int64_t> data, const std::string& unit,
                        const std::string& description, std::vector<hsize_t> shape) {
  shape = checked_shape(std::move(shape), data.size(), path_ + ": " + name);
  h5::Id d = dataset(name, H5T_STD_I64LE, shape, unit, description);
  if (!data.empty() && H5Dwrite(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    fail(path_, "cannot write dataset " + name);
}

void ResultsFile::write_scalar(const std::string& name, double value, const std::string& unit,
                               const std::string& description) {
  h5::Id d = dataset(name, H5T_IEEE_F64LE, {}, unit, description);
  if (H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value) < 0)
    fail(path_, "cannot write dataset " + name);
}

void ResultsFile::write(const std::string& group, const Table& table) {
  for (const Column& c : table.columns()) {
    const std::string name = group + "/" + c.name;
    if (c.integer) {
      const std::vector<std::int64_t> v(c.values.begin(), c.values.end());
      write(name, std::span<const std::int64_t>(v), c.unit, c.description);
    } else {
      write(name, std::span<const double>(c.values), c.unit, c.description);
    }
  }
}

void ResultsFile::use_reduced_units() {
  reduced_ = true;
  attribute("/", "units", std::string("reduced"));
}

void ResultsFile::attribute(const std::string& g, const std::string& name, const std::string& value) {
  h5::write_attr(group(g), name, value);
}

void ResultsFile::attribute(const std::string& g, const std::string& name, double value) {
  h5::write_attr(group(g), name, value);
}

void ResultsFile::attribute(const std::string& g, const std::string& name, std::int64_t value) {
  h5::write_attr(group(g), name, value);
}

void ResultsFile::close() {
  if (!file_.valid()) return;
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) fail(path_, "cannot write HDF5 file: " + h5::last_error());
  file_ = h5::Id();
  output_.commit();
}

}  // namespace granvdw::io
