#include "granvdw/h5md_reader.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

using h5::Id;

// step/time of a time-dependent element; H5MD 1.1 allows scalar datasets for
// fixed intervals (value_i = offset + i * interval).
template <class T>
std::vector<T> read_time_axis(hid_t group, const char* name, hsize_t rows, const std::string& where) {
  std::vector<T> out(rows);
  if (H5Lexists(group, name, H5P_DEFAULT) <= 0) return {};
  Id d(H5Dopen2(group, name, H5P_DEFAULT));
  const hid_t mt = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
  auto dims = h5::shape(d);
  if (dims.empty()) {
    T interval{};
    H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, &interval);
    T offset{};
    if (h5::has_attr(d, "offset")) {
      Id a(H5Aopen(d, "offset", H5P_DEFAULT));
      H5Aread(a, mt, &offset);
    }
    for (hsize_t i = 0; i < rows; ++i) out[i] = offset + static_cast<T>(i) * interval;
    return out;
  }
  if (dims.size() != 1) fail(where + "/" + name, "expected a one-dimensional dataset");
  out.resize(dims[0]);
  if (!out.empty() && H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(where + "/" + name, "cannot read");
  return out;
}

}  // namespace

double unit_scale(const std::string& unit, const std::string& where) {
  static const std::map<std::string, double> length = {
      {"m", 1}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}, {"µm", 1e-6}, {"micrometer", 1e-6},
      {"nm", 1e-9}, {"angstrom", 1e-10}, {"Å", 1e-10}, {"A", 1e-10}};
  if (unit.empty()) return 1;
  std::string u = unit;
  std::string per;
  for (const char* suffix : {" s-1", " / s", "/s", " ps-1", " fs-1"})
    if (u.size() > std::string(suffix).size() && u.ends_with(suffix)) {
      per = suffix;
      u.resize(u.size() - per.size());
    }
  auto it = length.find(u);
  if (it == length.end()) fail(where, "unknown unit \"" + unit + "\"");
  double s = it->second;
  if (per == " ps-1") s *= 1e12;
  if (per == " fs-1") s *= 1e15;
  return s;
}

H5mdReader::H5mdReader(const std::string& path, const std::string& group) : path_(path), group_(group) {
  h5::silence_errors();
  if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "not an HDF5 file (or missing)");
  file_ = Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  // Files of other writers may be in SWMR mode (or left flagged by a crash).
  if (!file_.valid()) file_ = Id(H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT));
  if (!file_.valid()) fail(path, "cannot open HDF5 file");
  if (!h5::exists(file_, "h5md")) warnings_.push_back(path + ": no /h5md group; reading it anyway");

  const std::string base = "particles/" + group;
  Id pos = h5::open_group(file_, base + "/position", path);
  Id value = h5::open_dataset(pos, "value", path + ": /" + base + "/position");
  const auto dims = h5::shape(value);
  if (dims.size() != 3 || dims[2] != 3)
    fail(path, "/" + base + "/position/value must have shape [frames, N, 3]");
  n_ = dims[1];
  const std::string where = path + ": /" + base + "/position";
  steps_ = read_time_axis<std::int64_t>(pos, "step", dims[0], where);
  times_ = read_time_axis<double>(pos, "time", dims[0], where);
  if (steps_.empty()) fail(where, "missing step dataset");
  std::size_t frames = std::min<std::size_t>(dims[0], steps_.size());
  if (!times_.empty()) frames = std::min(frames, times_.size());
  else times_.assign(steps_.size(), 0.0);
  if (frames < dims[0] || frames < steps_.size())
    warnings_.push_back(where + ": datasets of unequal length (killed run?); using the first " +
                        std::to_string(frames) + " frames");
  steps_.resize(frames);
  times_.resize(frames);
  if (h5::has_attr(value, "unit")) length_scale_ = unit_scale(h5::read_attr_string(value, "unit"), where);

  if (h5::exists(file_, base + "/velocity/value")) {
    Id v = h5::open_dataset(file_, base + "/velocity/value", path);
    if (h5::shape(v) == std::vector<hsize_t>{h5::shape(v)[0], n_, 3}) {
      has_velocity_ = true;
      if (h5::has_attr(v, "unit"))
        velocity_scale_ = unit_scale(h5::read_attr_string(v, "unit"), path + ": /" + base + "/velocity");
    }
  }

  Id box = h5::open_group(file_, base + "/box", path);
  if (h5::has_attr(box, "boundary")) {
    auto b = h5::read_attr_strings(box, "boundary");
    if (b.size() != 3) fail(path + ": /" + base + "/box", "boundary must name 3 directions");
    if (b[0] != "periodic" || b[1] != "periodic")
      fail(path + ": /" + base + "/box", "x and y must be periodic for this slab geometry");
  }
  std::vector<double> e;
  double edge_scale = length_scale_;
  if (h5::exists(box, "edges/value")) {  // time-dependent box: first frame
    Id d = h5::open_dataset(box, "edges/value", path);
    e = h5::read_array(box, "edges/value", path);
    if (h5::has_attr(d, "unit")) edge_scale = unit_scale(h5::read_attr_string(d, "unit"), path + ": box/edges");
  } else {
    Id d = h5::open_dataset(box, "edges", path + ": /" + base + "/box");
    e = h5::read_array(box, "edges", path);
    if (h5::has_attr(d, "unit")) edge_scale = unit_scale(h5::read_attr_string(d, "unit"), path + ": box/edges");
  }
  if (e.size() == 9) e = {e[0], e[4], e[8]};  // cuboid given as a matrix
  if (e.size() < 3) fail(path + ": /" + base + "/box/edges", "expected 3 edges");
  for (int k = 0; k < 3; ++k) edges_[k] = e[k] * edge_scale;

  if (h5::exists(file_, "observables/wall_position/value")) {
    Id wg = h5::open_group(file_, "observables/wall_position", path);
    Id wv = h5::open_dataset(wg, "value", path);
    const auto wd = h5::shape(wv);
    if (wd.size() != 2 || wd[1] != 2) fail(path, "/observables/wall_position/value must be [frames, 2]");
    wall_steps_ = read_time_axis<std::int64_t>(wg, "step", wd[0], path + ": /observables/wall_position");
    walls_ = h5::read_array(wg, "value", path);
    double ws = 1;
    if (h5::has_attr(wv, "unit")) ws = unit_scale(h5::read_attr_string(wv, "unit"), path + ": wall_position");
    for (auto& w : walls_) w *= ws;
    wall_steps_.resize(std::min<std::size_t>(wall_steps_.size(), walls_.size() / 2));
  }

  if (h5::exists(file_, "parameters/particles") ) {
    Id pg = h5::open_group(file_, "parameters/particles", path);
    if (h5::has_attr(pg, "diameter")) diameter_ = h5::read_attr_double(pg, "diameter");
  }
  if (h5::exists(file_, "parameters/config")) config_ = h5::read_string_dataset(file_, "parameters/config", path);

  // A killed run can leave an extended last frame that was never written
  // (NaN fill): drop it here, once, with a warning.
  if (!steps_.empty()) {
    std::vector<double> x, y, z;
    try {
      read_frame("position", steps_.size() - 1, x, y, z);
      bool bad = false;
      for (std::size_t i = 0; i < n_ && !bad; ++i) bad = !std::isfinite(x[i] + y[i] + z[i]);
      if (bad) {
        warnings_.push_back(where + ": last frame " + std::to_string(steps_.size() - 1) +
                            " is incomplete (killed run?); skipped");
        steps_.pop_back();
        times_.pop_back();
      }
    } catch (const Error&) {
      steps_.pop_back();
      times_.pop_back();
    }
  }
  // Without walls the box faces bound z; writers differ in where the box
  // starts, so take [0, Lz] unless the particles sit in [-Lz/2, Lz/2].
  if (!has_walls() && !steps_.empty()) {
    std::vector<double> x, y, z;
    read_frame("position", 0, x, y, z);
    const auto [lo, hi] = std::minmax_element(z.begin(), z.end());
    if (n_ > 0 && *lo < 0 && *lo >= -0.5 * edges_[2] && *hi <= 0.5 * edges_[2]) z_origin_ = -0.5 * edges_[2];
  }
}

void H5mdReader::read_frame(const std::string& element, std::size_t frame, std::vector<double>& a,
                            std::vector<double>& b, std::vector<double>& c) const {
  const std::string name = "particles/" + group_ + "/" + element + "/value";
  if (frame >= steps_.size() + 1) fail(path_ + ": /" + name, "frame " + std::to_string(frame) + " out of range");
  Id d(H5Dopen2(file_, name.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail(path_, "cannot open /" + name);
  Id fspace(H5Dget_space(d));
  hsize_t start[3] = {frame, 0, 0}, count[3] = {1, n_, 3};
  H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr);
  Id mspace(H5Screate_simple(3, count, nullptr));
  std::vector<double> buf(3 * n_);
  if (H5Dread(d, H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, buf.data()) < 0)
    fail(path_ + ": /" + name, "cannot read frame " + std::to_string(frame));
  a.resize(n_);
  b.resize(n_);
  c.resize(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    a[i] = buf[3 * i];
    b[i] = buf[3 * i + 1];
    c[i] = buf[3 * i + 2];
  }
}

void H5mdReader::positions(std::size_t frame, std::vector<double>& x, std::vector<double>& y,
                           std::vector<double>& z) const {
  if (frame >= n_frames()) fail(path_, "frame " + std::to_string(frame) + " out of range (" +
                                           std::to_string(n_frames()) + " frames)");
  read_frame("position", frame, x, y, z);
  const Box b = box(frame);
  const std::string where = path_ + ": /particles/" + group_ + "/position frame " + std::to_string(frame);
  // Soft contacts overlap walls by a few percent of d; allow a margin of 5 %
  // of the gap before calling a particle lost.
  const double tol = 0.05 * b.lz();
  for (std::size_t i = 0; i < n_; ++i) {
    x[i] *= length_scale_;
    y[i] *= length_scale_;
    z[i] *= length_scale_;
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]))
      fail(where, "particle " + std::to_string(i) + " has a non-finite coordinate");
    if (z[i] < b.zlo - tol || z[i] > b.zhi + tol)
      fail(where, "particle " + std::to_string(i) + " at z = " + std::to_string(z[i]) +
                      " lies outside the walls [" + std::to_string(b.zlo) + ", " + std::to_string(b.zhi) + "]");
    x[i] = Box::wrap(x[i], b.lx);
    y[i] = Box::wrap(y[i], b.ly);
  }
}

void H5mdReader::velocities(std::size_t frame, std::vector<double>& vx, std::vector<double>& vy,
                            std::vector<double>& vz) const {
  if (!has_velocity_) fail(path_, "no /particles/" + group_ + "/velocity");
  read_frame("velocity", frame, vx, vy, vz);
  for (std::size_t i = 0; i < n_; ++i) {
    vx[i] *= velocity_scale_;
    vy[i] *= velocity_scale_;
    vz[i] *= velocity_scale_;
  }
}

Box H5mdReader::box(std::size_t frame) const {
  Box b;
  b.lx = edges_[0];
  b.ly = edges_[1];
  b.zlo = z_origin_;
  b.zhi = z_origin_ + edges_[2];
  if (has_walls()) {
    const std::int64_t s = steps_.at(frame);
    auto it = std::lower_bound(wall_steps_.begin(), wall_steps_.end(), s);
    if (it == wall_steps_.end() || *it != s)
      fail(path_ + ": /observables/wall_position", "no row for step " + std::to_string(s) + " (frame " +
                                                       std::to_string(frame) + ")");
    const std::size_t k = static_cast<std::size_t>(it - wall_steps_.begin());
    b.zlo = walls_[2 * k];
    b.zhi = walls_[2 * k + 1];
  }
  return b;
}

bool H5mdReader::has_series(const std::string& name) const {
  return h5::exists(file_, "observables/" + name + "/value");
}

Series H5mdReader::series(const std::string& name) const {
  const std::string where = path_ + ": /observables/" + name;
  Id g = h5::open_group(file_, "observables/" + name, path_);
  Id v = h5::open_dataset(g, "value", where);
  const auto dims = h5::shape(v);
  Series s;
  s.width = dims.size() > 1 ? static_cast<int>(dims[1]) : 1;
  s.value = h5::read_array(g, "value", where);
  s.step = read_time_axis<std::int64_t>(g, "step", dims.empty() ? 0 : dims[0], where);
  s.time = read_time_axis<double>(g, "time", dims.empty() ? 0 : dims[0], where);
  std::size_t rows = std::min<std::size_t>(s.step.size(), s.value.size() / s.width);
  if (!s.time.empty()) rows = std::min(rows, s.time.size());
  s.step.resize(rows);
  s.time.resize(rows);
  s.value.resize(rows * s.width);
  return s;
}

}  // namespace granvdw
