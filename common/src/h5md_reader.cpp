#include "granvdw/h5md_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <new>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

using h5::Id;

// Values of one read; a larger shape is a corrupt header, not a trajectory
// (2^31 doubles are 16 GiB).
constexpr hsize_t kMaxValues = hsize_t{1} << 31;

std::string shape_text(const std::vector<hsize_t>& dims) {
  if (dims.empty()) return "[] (a scalar)";
  std::string s = "[";
  for (std::size_t k = 0; k < dims.size(); ++k) s += (k ? ", " : "") + std::to_string(dims[k]);
  return s + "]";
}

hsize_t value_count(const std::vector<hsize_t>& dims, const std::string& where) {
  hsize_t n = 1;
  for (hsize_t e : dims) {
    if (e != 0 && n > kMaxValues / e) fail(where, "has shape " + shape_text(dims) + ": too large to read");
    n *= e;
  }
  return n;
}

template <class T>
std::vector<T> buffer(hsize_t n, const std::string& where) {
  try {
    return std::vector<T>(n);
  } catch (const std::bad_alloc&) {
    fail(where, "too large to read (" + std::to_string(n) + " values): out of memory");
  }
}

Id open_numeric(hid_t loc, const std::string& name, const std::string& where) {
  if (!h5::exists(loc, name)) fail(where, "missing dataset " + name);
  Id d(H5Dopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail(where + "/" + name, "cannot open: " + h5::last_error());
  h5::require_numeric(d, where + "/" + name);
  return d;
}

std::vector<double> read_all(hid_t d, const std::string& where) {
  auto v = buffer<double>(value_count(h5::shape(d), where), where);
  if (!v.empty() && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail(where, "cannot read: " + h5::last_error());
  return v;
}

// The unit attribute of a dataset; empty when absent.
std::string unit_of(hid_t d, const std::string& where) {
  return h5::has_attr(d, "unit") ? h5::read_attr_string(d, "unit", where) : std::string();
}

bool dimensionless(const std::string& unit, const std::string& where) {
  try {
    return parse_unit(unit, where).dimensionless();
  } catch (const Error&) {
    return false;  // unit_factor reports it with the accepted units
  }
}

// Factor to seconds of a time dataset; 1 without a unit.
double time_factor(hid_t d, const std::string& file, const std::string& object) {
  const std::string u = unit_of(d, file + ": " + object);
  return dimensionless(u, file) ? 1.0 : unit_factor(u, 0, 1, file, object);
}

// step/time of a time-dependent element, `rows` long for the scalar form of
// H5MD 1.1 (fixed intervals: value_i = offset + i * interval); empty when
// absent.
template <class T>
std::vector<T> read_time_axis(hid_t group, const char* name, hsize_t rows, const std::string& file,
                              const std::string& object) {
  if (H5Lexists(group, name, H5P_DEFAULT) <= 0) return {};
  const std::string where = file + ": " + object + "/" + name;
  Id d(H5Dopen2(group, name, H5P_DEFAULT));
  if (!d.valid()) fail(where, "cannot open: " + h5::last_error());
  h5::require_numeric(d, where);
  const hid_t mt = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
  const auto dims = h5::shape(d);
  if (dims.empty()) {
    // In double: an int64 interval or offset near its range would overflow.
    double interval = 0, offset = 0;
    if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &interval) < 0)
      fail(where, "cannot read: " + h5::last_error());
    if (h5::has_attr(d, "offset")) offset = h5::read_attr_double(d, "offset", where);
    auto out = buffer<T>(value_count({rows}, where), where);
    for (hsize_t i = 0; i < rows; ++i) {
      const double v = offset + static_cast<double>(i) * interval;
      if (!std::isfinite(v) || (std::is_integral_v<T> && std::fabs(v) >= 0x1p62))
        fail(where, "fixed interval " + std::to_string(interval) + " from " + std::to_string(offset) +
                        " leaves the range of steps and times at row " + std::to_string(i));
      out[i] = static_cast<T>(v);
    }
    return out;
  }
  if (dims.size() != 1) fail(where, "must be one-dimensional; has shape " + shape_text(dims));
  auto out = buffer<T>(value_count(dims, where), where);
  if (!out.empty() && H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(where, "cannot read: " + h5::last_error());
  return out;
}

void require_increasing(const std::vector<std::int64_t>& steps, const std::string& where) {
  for (std::size_t k = 1; k < steps.size(); ++k)
    if (steps[k] <= steps[k - 1])
      fail(where, "steps must increase (row " + std::to_string(k) + ": " + std::to_string(steps[k]) + " after " +
                      std::to_string(steps[k - 1]) + ")");
}

// Row `k` of an edges array of rows of 3 (a vector) or 9 (a matrix): the
// three edges of a cuboid; a matrix with off-diagonal terms is a triclinic
// box, which the slab analysis cannot take.
void cuboid_row(const std::vector<double>& v, std::size_t k, std::size_t width, double* out,
                const std::string& where) {
  const double* r = v.data() + k * width;
  if (width == 9) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != j && r[3 * i + j] != 0)
          fail(where, "is a triclinic box (edges as a matrix with off-diagonal terms): only cuboid boxes "
                      "are analysed");
    out[0] = r[0];
    out[1] = r[4];
    out[2] = r[8];
  } else {
    std::copy(r, r + 3, out);
  }
}

}  // namespace

H5mdReader::H5mdReader(const std::string& path, const std::string& group, std::optional<double> length_unit,
                       std::optional<std::array<double, 2>> walls)
    : path_(path), group_(group) {
  h5::silence_errors();
  open_file();
  if (!h5::exists(file_, "h5md")) warnings_.push_back(path + ": no /h5md group; reading it anyway");
  choose_group();
  base_ = "particles/" + group_;
  read_positions(length_unit);
  take_given_walls(walls);
  read_velocity();
  read_box();
  if (given_walls_ && h5::exists(file_, "observables/wall_position/value"))
    warnings_.push_back(path + ": the walls given (--walls) replace /observables/wall_position");
  if (!given_walls_) read_walls();
  read_parameters();
  drop_unwritten_last_frame();
  find_z_origin();
}

// The frames: the position dataset's shape, its step and time axes (cut to
// the frames every one of them holds) and the length unit.
void H5mdReader::read_positions(std::optional<double> length_unit) {
  const std::string& path = path_;
  const std::string object = "/" + base_ + "/position";
  Id pos = h5::open_group(file_, base_ + "/position", path);
  Id value = open_numeric(pos, "value", path + ": " + object);
  const auto dims = h5::shape(value);
  if (dims.size() != 3 || dims[2] != 3)
    fail(path, object + "/value must have shape [frames, N, 3]; it has " + shape_text(dims));
  n_ = dims[1];
  if (n_ == 0) fail(path, object + "/value holds no particles (shape " + shape_text(dims) + ")");
  value_count({n_, 3}, path + ": " + object + "/value");
  const std::string where = path + ": " + object;
  steps_ = read_time_axis<std::int64_t>(pos, "step", dims[0], path, object);
  times_ = read_time_axis<double>(pos, "time", dims[0], path, object);
  if (steps_.empty() && dims[0] > 0) fail(where, "missing step dataset");
  std::size_t frames = std::min<std::size_t>(dims[0], steps_.size());
  if (!times_.empty()) {
    frames = std::min(frames, times_.size());
    Id t(H5Dopen2(pos, "time", H5P_DEFAULT));
    const double f = time_factor(t, path, object + "/time");
    for (double& x : times_) x *= f;
  } else {
    times_.assign(steps_.size(), 0.0);
  }
  if (frames < dims[0] || frames < steps_.size())
    warnings_.push_back(where + ": datasets of unequal length (killed run?); using the first " +
                        std::to_string(frames) + " frames");
  steps_.resize(frames);
  times_.resize(frames);
  read_units(value, length_unit);
}

// The wall planes given by the caller (--walls), in the file's length unit.
void H5mdReader::take_given_walls(std::optional<std::array<double, 2>> walls) {
  if (!walls) return;
  given_walls_ = std::array<double, 2>{(*walls)[0] * length_scale_, (*walls)[1] * length_scale_};
  if (!((*given_walls_)[1] > (*given_walls_)[0]) || !std::isfinite((*given_walls_)[0]) ||
      !std::isfinite((*given_walls_)[1]))
    fail(path_, "the walls given (--walls) must be finite with ZLO < ZHI");
}

// The diameter and the run's configuration, where the file has them.
void H5mdReader::read_parameters() {
  const std::string& path = path_;
  if (h5::exists(file_, "parameters/particles")) {
    Id pg = h5::open_group(file_, "parameters/particles", path);
    if (h5::has_attr(pg, "diameter")) {
      const double d = h5::read_attr_double(pg, "diameter", path + ": /parameters/particles");
      if (d > 0 && std::isfinite(d)) diameter_ = d * (reduced_ ? length_scale_ : 1.0);
      else warnings_.push_back(path + ": /parameters/particles diameter " + std::to_string(d) + " ignored");
    }
  }
  if (h5::exists(file_, "parameters/config")) {
    try {
      config_ = h5::read_string_dataset(file_, "parameters/config", path);
    } catch (const Error& e) {
      warnings_.push_back(std::string(e.what()) + "; run parameters unknown");
    }
  }
}

// Without walls the box faces bound z; writers differ in where the box
// starts, so take [0, Lz] unless the particles sit in [-Lz/2, Lz/2].
void H5mdReader::find_z_origin() {
  if (!has_walls() && !given_walls_ && !steps_.empty()) {
    std::vector<double> x, y, z;
    read_frame("position", 0, x, y, z);
    const double lz = box(0).lz();
    for (double& v : z) v *= length_scale_;
    const auto [lo, hi] = std::minmax_element(z.begin(), z.end());
    if (*lo < 0 && *lo >= -0.5 * lz && *hi <= 0.5 * lz) z_origin_ = -0.5 * lz;
  }
}

void H5mdReader::open_file() {
  std::error_code ec;
  // (The wording of the first is matched by data/bad-configs.)
  if (!std::filesystem::exists(path_, ec)) fail(path_, "not an HDF5 file (or missing): no such file");
  if (std::filesystem::is_directory(path_, ec)) fail(path_, "is a directory, not an HDF5 file");
  if (H5Fis_hdf5(path_.c_str()) <= 0) fail(path_, "not an HDF5 file");
  // A running (or killed) granvdw-sim's file opens as a SWMR reader: the
  // frames whose step is written so far.
  std::string reason;
  file_ = h5::open_readonly(path_, &reason);
  if (file_.valid()) return;
  if (reason.find("lock") != std::string::npos || reason.find("errno = 11,") != std::string::npos)
    fail(path_, "is locked: another process has it open for writing without SWMR (another program, or a "
                "granvdw-sim older than SWMR trajectories). To read the frames flushed so far, run with "
                "HDF5_USE_FILE_LOCKING=FALSE in the environment (a read-only view; the last frame may be "
                "incomplete and is then skipped). HDF5 said: " + reason);
  fail(path_, "cannot open HDF5 file: " + reason);
}

void H5mdReader::choose_group() {
  if (!h5::exists(file_, "particles")) fail(path_, "no /particles group: not an H5MD trajectory");
  Id particles = h5::open_group(file_, "particles", path_);
  std::vector<std::string> groups;
  H5G_info_t info{};
  if (H5Gget_info(particles, &info) < 0) fail(path_ + ": /particles", "cannot list: " + h5::last_error());
  for (hsize_t k = 0; k < info.nlinks && k < 4096; ++k) {
    const ssize_t len = H5Lget_name_by_idx(particles, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (len <= 0) continue;
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    H5Lget_name_by_idx(particles, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(len));
    if (Id g(H5Gopen2(particles, name.c_str(), H5P_DEFAULT)); g.valid()) groups.push_back(name);
  }
  std::string list;
  for (const std::string& g : groups) list += (list.empty() ? "" : ", ") + g;
  if (!group_.empty()) {
    if (std::find(groups.begin(), groups.end(), group_) == groups.end())
      fail(path_, "no particles group '" + group_ + "' (--group); the file has: " + (list.empty() ? "none" : list));
    return;
  }
  if (groups.empty()) fail(path_, "/particles holds no group of particles");
  if (groups.size() > 1)
    fail(path_, "has several particles groups (" + list + "): choose one with --group");
  group_ = groups.front();
}

void H5mdReader::read_units(hid_t value, std::optional<double> length_unit) {
  const std::string object = "/" + base_ + "/position/value";
  const std::string unit = unit_of(value, path_ + ": " + object);
  if (!dimensionless(unit, path_)) {
    length_scale_ = unit_factor(unit, 1, 0, path_, object);
    return;
  }
  reduced_ = true;
  if (!length_unit || !(*length_unit > 0))
    fail(path_, object + " has no unit (reduced units): its lengths can be read only as multiples of the "
                "particle diameter, which must then be given (--diameter)");
  length_scale_ = *length_unit;
}

double H5mdReader::length_factor(hid_t d, const std::string& object) const {
  const std::string unit = unit_of(d, path_ + ": " + object);
  return dimensionless(unit, path_) ? length_scale_ : unit_factor(unit, 1, 0, path_, object);
}

void H5mdReader::read_velocity() {
  const std::string object = "/" + base_ + "/velocity/value";
  if (!h5::exists(file_, base_ + "/velocity/value")) return;
  Id v;
  try {
    v = open_numeric(file_, base_ + "/velocity/value", path_);
  } catch (const Error& e) {
    warnings_.push_back(std::string(e.what()) + "; velocities ignored");
    return;
  }
  const auto dims = h5::shape(v);
  if (dims.size() != 3 || dims[1] != n_ || dims[2] != 3) {
    warnings_.push_back(path_ + ": " + object + " has shape " + shape_text(dims) + ", not [frames, " +
                        std::to_string(n_) + ", 3]; velocities ignored");
    return;
  }
  const std::string unit = unit_of(v, path_ + ": " + object);
  if (dimensionless(unit, path_)) {
    warnings_.push_back(path_ + ": " + object + " has no unit; velocities ignored");
    return;
  }
  velocity_scale_ = unit_factor(unit, 1, -1, path_, object);
  has_velocity_ = true;
}

void H5mdReader::read_box() {
  const std::string object = "/" + base_ + "/box";
  Id box = h5::open_group(file_, base_ + "/box", path_);
  const std::string at = path_ + ": " + object;
  if (h5::has_attr(box, "dimension")) {
    const double dim = h5::read_attr_double(box, "dimension", at);
    if (dim != 3) fail(at, "has dimension " + std::to_string(dim) + ": only three-dimensional boxes are analysed");
  }
  if (h5::has_attr(box, "boundary")) {
    const auto b = h5::read_attr_strings(box, "boundary", at);
    if (b.size() != 3) fail(at, "boundary must name 3 directions; it has " + std::to_string(b.size()));
    for (const std::string& s : b)
      if (s != "periodic" && s != "none") fail(at, "boundary '" + s + "' is neither 'periodic' nor 'none'");
    if (b[0] != "periodic" || b[1] != "periodic")
      fail(at, "x and y must be periodic for this slab geometry (boundary " + b[0] + ", " + b[1] + ", " + b[2] + ")");
    if (b[2] == "periodic" && !given_walls_)
      fail(at, "is periodic in z: the slab analysis needs walls bounding z (boundary 'none' in z), or give "
               "their planes with --walls ZLO,ZHI");
  }
  std::vector<double> e;
  std::vector<hsize_t> dims;
  std::size_t rows = 1;
  double scale = 1;
  if (h5::exists(box, "edges/value")) {  // time-dependent box
    Id g = h5::open_group(box, "edges", at);
    Id d = open_numeric(g, "value", at + "/edges");
    dims = h5::shape(d);
    if (dims.size() < 2 || dims.size() > 3 || dims[1] != 3 || (dims.size() == 3 && dims[2] != 3))
      fail(path_, object + "/edges/value must have shape [frames, 3] (or [frames, 3, 3]); it has " + shape_text(dims));
    e = read_all(d, at + "/edges/value");
    scale = length_factor(d, object + "/edges/value");
    edge_steps_ = read_time_axis<std::int64_t>(g, "step", dims[0], path_, object + "/edges");
    if (edge_steps_.empty()) fail(at + "/edges", "missing step dataset");
    rows = std::min<std::size_t>(dims[0], edge_steps_.size());
    if (rows == 0) fail(at + "/edges", "holds no rows");
    edge_steps_.resize(rows);
    require_increasing(edge_steps_, at + "/edges/step");
    dims.erase(dims.begin());
  } else {
    Id d = open_numeric(box, "edges", at);
    dims = h5::shape(d);
    if (dims != std::vector<hsize_t>{3} && dims != std::vector<hsize_t>{3, 3})
      fail(path_, object + "/edges must have shape [3] (or [3, 3]); it has " + shape_text(dims));
    e = read_all(d, at + "/edges");
    scale = length_factor(d, object + "/edges");
  }
  const std::size_t width = dims.size() == 2 ? 9 : 3;
  edges_.resize(3 * rows);
  for (std::size_t k = 0; k < rows; ++k) {
    cuboid_row(e, k, width, &edges_[3 * k], at + "/edges");
    for (int i = 0; i < 3; ++i) {
      double& x = edges_[3 * k + i];
      x *= scale;
      if (!(x > 0) || !std::isfinite(x))
        fail(at + "/edges", "edges must be positive and finite (row " + std::to_string(k) + ")");
    }
  }
}

void H5mdReader::read_walls() {
  if (!h5::exists(file_, "observables/wall_position/value")) return;
  const std::string object = "/observables/wall_position";
  const std::string at = path_ + ": " + object;
  Id wg = h5::open_group(file_, "observables/wall_position", path_);
  Id wv = open_numeric(wg, "value", at);
  const auto wd = h5::shape(wv);
  if (wd.size() != 2 || wd[1] != 2)
    fail(path_, object + "/value must have shape [frames, 2]; it has " + shape_text(wd));
  wall_steps_ = read_time_axis<std::int64_t>(wg, "step", wd[0], path_, object);
  if (wall_steps_.empty() && wd[0] > 0) fail(at, "missing step dataset");
  walls_ = read_all(wv, at + "/value");
  const double ws = length_factor(wv, object + "/value");
  for (auto& w : walls_) w *= ws;
  wall_steps_.resize(std::min<std::size_t>(wall_steps_.size(), walls_.size() / 2));
  require_increasing(wall_steps_, at + "/step");
}

void H5mdReader::drop_unwritten_last_frame() {
  // A killed run can leave an extended last frame that was never written
  // (NaN fill): drop it here, once, with a warning.
  if (steps_.empty()) return;
  const std::string where = path_ + ": /" + base_ + "/position";
  std::vector<double> x, y, z;
  try {
    read_frame("position", steps_.size() - 1, x, y, z);
    bool bad = false;
    for (std::size_t i = 0; i < n_ && !bad; ++i) bad = !std::isfinite(x[i] + y[i] + z[i]);
    if (!bad) return;
    warnings_.push_back(where + ": last frame " + std::to_string(steps_.size() - 1) +
                        " is incomplete (killed run?); skipped");
  } catch (const Error& e) {
    warnings_.push_back(std::string(e.what()) + "; last frame skipped");
  }
  steps_.pop_back();
  times_.pop_back();
}

void H5mdReader::read_frame(const std::string& element, std::size_t frame, std::vector<double>& a,
                            std::vector<double>& b, std::vector<double>& c) const {
  const std::string name = base_ + "/" + element + "/value";
  const std::string where = path_ + ": /" + name;
  Id d(H5Dopen2(file_, name.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail(where, "cannot open: " + h5::last_error());
  const auto dims = h5::shape(d);
  if (dims.size() != 3 || frame >= dims[0])
    fail(where, "frame " + std::to_string(frame) + " is beyond the dataset (shape " + shape_text(dims) + ")");
  Id fspace(H5Dget_space(d));
  hsize_t start[3] = {frame, 0, 0}, count[3] = {1, n_, 3};
  if (H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr) < 0)
    fail(where, "cannot select frame " + std::to_string(frame));
  Id mspace(H5Screate_simple(3, count, nullptr));
  auto buf = buffer<double>(3 * n_, where);
  if (H5Dread(d, H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, buf.data()) < 0)
    fail(where, "cannot read frame " + std::to_string(frame) + ": " + h5::last_error());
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
  for (std::size_t i = 0; i < n_; ++i) {
    x[i] *= length_scale_;
    y[i] *= length_scale_;
    z[i] *= length_scale_;
  }
  check_and_wrap(box(frame), x, y, z, path_ + ": /" + base_ + "/position frame " + std::to_string(frame));
}

void H5mdReader::velocities(std::size_t frame, std::vector<double>& vx, std::vector<double>& vy,
                            std::vector<double>& vz) const {
  if (!has_velocity_) fail(path_, "no usable /" + base_ + "/velocity");
  read_frame("velocity", frame, vx, vy, vz);
  for (std::size_t i = 0; i < n_; ++i) {
    vx[i] *= velocity_scale_;
    vy[i] *= velocity_scale_;
    vz[i] *= velocity_scale_;
  }
}

Box H5mdReader::box(std::size_t frame) const {
  const std::int64_t s = steps_.at(frame);
  const auto no_row = [&](const std::string& object) {
    fail(path_ + ": " + object, "no row for step " + std::to_string(s) + " (frame " + std::to_string(frame) + ")");
  };
  std::size_t row = 0;
  if (!edge_steps_.empty()) {  // the box of that step, or the last one set before it
    auto it = std::upper_bound(edge_steps_.begin(), edge_steps_.end(), s);
    if (it == edge_steps_.begin()) no_row("/" + base_ + "/box/edges");
    row = static_cast<std::size_t>(it - edge_steps_.begin()) - 1;
  }
  Box b;
  b.lx = edges_[3 * row];
  b.ly = edges_[3 * row + 1];
  b.zlo = z_origin_;
  b.zhi = z_origin_ + edges_[3 * row + 2];
  if (given_walls_) {
    b.zlo = (*given_walls_)[0];
    b.zhi = (*given_walls_)[1];
  } else if (has_walls()) {
    auto it = std::lower_bound(wall_steps_.begin(), wall_steps_.end(), s);
    if (it == wall_steps_.end() || *it != s) no_row("/observables/wall_position");
    const std::size_t k = static_cast<std::size_t>(it - wall_steps_.begin());
    b.zlo = walls_[2 * k];
    b.zhi = walls_[2 * k + 1];
    if (!(b.zhi > b.zlo) || !std::isfinite(b.zlo) || !std::isfinite(b.zhi))
      fail(path_ + ": /observables/wall_position", "walls at step " + std::to_string(s) + " are not ordered (" +
                                                       std::to_string(b.zlo) + ", " + std::to_string(b.zhi) + ")");
  }
  return b;
}

bool H5mdReader::has_series(const std::string& name) const {
  return h5::exists(file_, "observables/" + name + "/value");
}

Series H5mdReader::series(const std::string& name) const {
  const std::string object = "/observables/" + name;
  const std::string where = path_ + ": " + object;
  Id g = h5::open_group(file_, "observables/" + name, path_);
  Id v = open_numeric(g, "value", where);
  const auto dims = h5::shape(v);
  if (dims.empty() || dims.size() > 2)
    fail(path_, object + "/value must have shape [rows] or [rows, width]; it has " + shape_text(dims));
  if (dims.size() == 2 && dims[1] == 0) fail(path_, object + "/value has no columns (shape " + shape_text(dims) + ")");
  Series s;
  s.width = dims.size() == 2 ? static_cast<int>(std::min<hsize_t>(dims[1], kMaxValues)) : 1;
  s.value = read_all(v, where + "/value");
  s.step = read_time_axis<std::int64_t>(g, "step", dims[0], path_, object);
  s.time = read_time_axis<double>(g, "time", dims[0], path_, object);
  if (s.step.empty() && dims[0] > 0) fail(where, "missing step dataset");
  std::size_t rows = std::min<std::size_t>(s.step.size(), s.value.size() / static_cast<std::size_t>(s.width));
  if (!s.time.empty()) {
    rows = std::min(rows, s.time.size());
    Id t(H5Dopen2(g, "time", H5P_DEFAULT));
    const double f = time_factor(t, path_, object + "/time");
    for (double& x : s.time) x *= f;
  }
  s.step.resize(rows);
  s.time.resize(rows);
  s.value.resize(rows * static_cast<std::size_t>(s.width));
  return s;
}

}  // namespace granvdw
