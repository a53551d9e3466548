#include "granvdw/h5md_writer.hpp"

#include <toml++/toml.h>
#include <cmath>
#include <filesystem>
#include <limits>

#include "granvdw/error.hpp"
#include "granvdw/version.hpp"

namespace granvdw {
namespace {

using h5::Id;

// Time-dependent element: step, time and value datasets, all growing in
// their first dimension.
void create_element(hid_t parent, const std::string& name, hid_t type, const std::vector<hsize_t>& row,
                    const std::string& unit, hsize_t chunk_rows, bool compress) {
  Id g = h5::create_group(parent, name);
  auto make = [&](const char* dname, hid_t t, const std::vector<hsize_t>& r, hsize_t crow, bool nan_fill, bool zip) {
    std::vector<hsize_t> dims{0}, maxd{H5S_UNLIMITED}, chunk{crow};
    for (auto e : r) {
      dims.push_back(e);
      maxd.push_back(e);
      chunk.push_back(e);
    }
    Id space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxd.data()));
    Id dcpl(H5Pcreate(H5P_DATASET_CREATE));
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    if (nan_fill) {  // an extended but unwritten (killed) frame reads as NaN
      const double nan = std::numeric_limits<double>::quiet_NaN();
      H5Pset_fill_value(dcpl, H5T_NATIVE_DOUBLE, &nan);
    }
    if (zip) {
      H5Pset_shuffle(dcpl);
      H5Pset_deflate(dcpl, 1);
    }
    Id d(H5Dcreate2(g, dname, t, space, H5P_DEFAULT, dcpl, H5P_DEFAULT));
    if (!d.valid()) fail(name, "cannot create dataset: " + h5::error_reason());
    return d;
  };
  make("step", H5T_STD_I64LE, {}, 1024, false, false);
  Id t = make("time", H5T_IEEE_F64LE, {}, 1024, false, false);
  h5::write_attr(t, "unit", std::string("s"));
  const bool is_float = H5Tget_class(type) == H5T_FLOAT;
  Id v = make("value", type, row, chunk_rows, is_float, compress);
  if (!unit.empty()) h5::write_attr(v, "unit", unit);
}

// File access for SWMR writing: latest format bounds (which SWMR needs);
// with `clear_flags`, also clears the "open for writing" flags that a killed
// run leaves in the superblock (what h5clear -s does). Only one simulator
// writes a file (RUN.h5.lock), so such flags are always stale.
Id swmr_fapl(bool clear_flags) {
  Id fapl(H5Pcreate(H5P_FILE_ACCESS));
  if (!fapl.valid() || H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST) < 0)
    fail("HDF5", "cannot set the file format bounds: " + h5::error_reason());
  if (clear_flags) {
    hbool_t clear = true;
    if (H5Pset(fapl, "clear_status_flags", &clear) < 0)
      fail("HDF5", "cannot ask to clear the file's status flags: " + h5::error_reason());
  }
  return fapl;
}

hsize_t rows(hid_t d) { return h5::shape(d).at(0); }

void append_row(hid_t parent, const std::string& path, hid_t memtype, const void* data) {
  Id d(H5Dopen2(parent, path.c_str(), H5P_DEFAULT));
  if (!d.valid()) fail(path, "cannot open dataset for appending: " + h5::error_reason());
  auto dims = h5::shape(d);
  const hsize_t at = dims[0];
  dims[0] = at + 1;
  if (H5Dset_extent(d, dims.data()) < 0) fail(path, h5::error_reason());
  Id fspace(H5Dget_space(d));
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = at;
  count[0] = 1;
  H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Id mspace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
  if (H5Dwrite(d, memtype, mspace, fspace, H5P_DEFAULT, data) < 0) fail(path, h5::error_reason());
  h5::close(d, path);
}

// A row becomes visible to readers when its step is written: values first,
// flushed to the file, then time and step. HDF5 may write cached metadata to
// disk at any moment, so without the flush in between a killed run could
// leave a step pointing at an unwritten (NaN) row.
void append_stamp(hid_t parent, const std::string& name, std::int64_t step, double time) {
  append_row(parent, name + "/time", H5T_NATIVE_DOUBLE, &time);
  append_row(parent, name + "/step", H5T_NATIVE_INT64, &step);
}

// Keep only rows with step <= last_step.
void truncate_element(hid_t parent, const std::string& name, std::int64_t last_step) {
  Id sd(H5Dopen2(parent, (name + "/step").c_str(), H5P_DEFAULT));
  if (!sd.valid()) fail(name, "missing dataset step");
  std::vector<std::int64_t> steps(rows(sd));
  if (!steps.empty() && H5Dread(sd, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps.data()) < 0)
    fail(name + "/step", h5::error_reason());
  hsize_t keep = 0;
  while (keep < steps.size() && steps[keep] <= last_step) ++keep;
  for (const char* part : {"/step", "/time", "/value"}) {
    Id d(H5Dopen2(parent, (name + part).c_str(), H5P_DEFAULT));
    if (!d.valid()) fail(name + part, "missing dataset");
    auto dims = h5::shape(d);
    dims[0] = std::min<hsize_t>(keep, dims[0]);
    if (H5Dset_extent(d, dims.data()) < 0) fail(name + part, "cannot truncate: " + h5::error_reason());
    h5::close(d, name + part);
  }
}

void write_parameters(hid_t file, const H5mdLayout& layout) {
  const std::string& config_toml = layout.config_toml;
  Id p = h5::create_group(file, "parameters");
  h5::write_attr(p, "program", std::string("granvdw-sim"));
  h5::write_attr(p, "version", std::string(kVersion));
  h5::write_string_dataset(p, "config", config_toml);
  // Every key also as an attribute of /parameters/<section>, so that plain
  // h5py scripts need no TOML parser.
  const toml::table t = toml::parse(config_toml);
  for (auto&& [sec, node] : t) {
    Id g = h5::create_group(p, std::string(sec.str()));
    for (auto&& [key, value] : *node.as_table()) {
      const std::string k(key.str());
      if (auto v = value.value_exact<double>())
        h5::write_attr(g, k, *v);
      else if (auto i = value.value_exact<std::int64_t>())
        h5::write_attr(g, k, *i);
      else if (auto b = value.value_exact<bool>())
        h5::write_attr(g, k, static_cast<std::int64_t>(*b));
      else if (auto s = value.value_exact<std::string>())
        h5::write_attr(g, k, *s);
    }
  }
  if (layout.derived.empty()) return;
  Id g = h5::create_group(p, "derived");
  for (const H5mdLayout::Derived& d : layout.derived) {
    h5::write_attr(g, d.name, d.value);
    h5::write_attr(g, d.name + "_unit", d.unit);
  }
  if (!layout.damping_mass.empty()) h5::write_attr(g, "damping_mass", layout.damping_mass);
}

}  // namespace

H5mdWriter H5mdWriter::create(const std::string& path, const H5mdLayout& layout, bool overwrite) {
  h5::silence_errors();
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) fail(path, "is a directory, not a trajectory file");
  if (fs::exists(path) && !overwrite)
    fail(path, "exists; refusing to overwrite a trajectory (use --force, or --resume to continue it)");
  if (fs::exists(path) && h5::held_by_another_process(path))
    fail(path, "is open in another program (HDF5 file lock); not overwritten");
  // Built under a temporary name and renamed over `path` only when complete:
  // an existing file is replaced, never truncated, so a program still
  // reading it keeps its data.
  const std::string tmp = path + ".tmp";
  H5mdWriter w;
  w.path_ = path;
  w.layout_ = layout;
  // Latest file format, for SWMR: readers follow the run while it appends.
  // A killed run leaves the file flagged "open for writing"; SWMR readers
  // (granvdw-analyze, h5py swmr=True) still open it, and --resume clears it.
  Id fapl = swmr_fapl(false);
  w.file_ = Id(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl));
  if (!w.file_.valid()) {
    const std::string why = h5::open_failure(tmp);
    std::error_code ec;
    if (!fs::is_directory(tmp)) fs::remove(tmp, ec);  // created, then the superblock did not fit
    fail(path, "cannot create HDF5 file: " + why);
  }
  try {
    w.build();
    // Every object and attribute exists now: SWMR forbids creating more.
    if (H5Fstart_swmr_write(w.file_) < 0) fail("SWMR", "cannot start SWMR writing: " + h5::error_reason());
  } catch (const Error& e) {
    w.file_ = Id();
    std::error_code ec;
    fs::remove(tmp, ec);
    fail(path, std::string("cannot create trajectory: ") + e.what());
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    w.file_ = Id();
    fs::remove(tmp, ec);
    fail(path, "cannot create trajectory: " + ec.message());
  }
  return w;
}

void H5mdWriter::build() {
  H5mdWriter& w = *this;
  const H5mdLayout& layout = layout_;

  Id h5md = h5::create_group(w.file_, "h5md");
  h5::write_attr(h5md, "version", std::vector<int>{1, 1});
  Id author = h5::create_group(h5md, "author");
  const char* user = std::getenv("USER");
  h5::write_attr(author, "name", std::string(user ? user : "unknown"));
  Id creator = h5::create_group(h5md, "creator");
  h5::write_attr(creator, "name", std::string("granvdw-sim"));
  h5::write_attr(creator, "version", std::string(kVersion));

  Id all = h5::create_group(w.file_, "particles/all");
  Id box = h5::create_group(all, "box");
  h5::write_attr(box, "dimension", static_cast<std::int64_t>(3));
  h5::write_attr(box, "boundary", std::vector<std::string>{"periodic", "periodic", "none"});
  h5::write_array(box, "edges", {layout.lx, layout.ly, layout.lz}, {3});
  Id edges(H5Dopen2(box, "edges", H5P_DEFAULT));
  h5::write_attr(edges, "unit", std::string("m"));

  // The particles' identities, time-independent (H5MD 1.1): particle i is
  // row i of every frame. The XDMF's vertex cells point here instead of
  // repeating N numbers in every frame.
  std::vector<std::uint32_t> ids(layout.n);
  for (std::size_t i = 0; i < layout.n; ++i) ids[i] = static_cast<std::uint32_t>(i);
  h5::write_array(all, "id", ids);

  const hid_t ftype = layout.double_precision ? H5T_IEEE_F64LE : H5T_IEEE_F32LE;
  const std::vector<hsize_t> row{layout.n, 3};
  create_element(all, "position", ftype, row, "m", 1, true);
  if (layout.velocities) create_element(all, "velocity", ftype, row, "m s-1", 1, true);

  Id obs = h5::create_group(w.file_, "observables");
  for (const auto& s : layout.observables) {
    std::vector<hsize_t> r;
    if (s.width > 1) r.push_back(static_cast<hsize_t>(s.width));
    create_element(obs, s.name, H5T_IEEE_F64LE, r, s.unit, 256, false);
  }
  create_element(obs, "wall_position", H5T_IEEE_F64LE, {2}, "m", 256, false);
  write_parameters(w.file_, layout);
  if (H5Fflush(w.file_, H5F_SCOPE_GLOBAL) < 0) fail("flush", h5::error_reason());
}

H5mdWriter H5mdWriter::append(const std::string& path, const H5mdLayout& layout, std::int64_t last_step) {
  h5::silence_errors();
  H5mdWriter w;
  w.path_ = path;
  w.layout_ = layout;
  // Files of older versions (superblock < 3) cannot be SWMR-written: those
  // are appended to as before, in their own format.
  Id fapl = swmr_fapl(true);
  if (H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_LATEST) < 0)
    fail(path, "cannot set the file format bounds: " + h5::error_reason());
  w.file_ = Id(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl));
  if (!w.file_.valid()) fail(path, "cannot open trajectory for resuming: " + h5::open_failure(path));
  H5F_info2_t info;
  if (H5Fget_info2(w.file_, &info) < 0) fail(path, "cannot read the superblock: " + h5::error_reason());
  const bool swmr = info.super.version >= 3;
  if (swmr) {
    h5::close(w.file_, path);
    w.file_ = Id(H5Fopen(path.c_str(), H5F_ACC_RDWR, swmr_fapl(true)));
    if (!w.file_.valid()) fail(path, "cannot open trajectory for resuming: " + h5::open_failure(path));
  }
  try {
    Id all = h5::open_group(w.file_, "particles/all", path);
    truncate_element(all, "position", last_step);
    if (layout.velocities) truncate_element(all, "velocity", last_step);
    Id obs = h5::open_group(w.file_, "observables", path);
    for (const auto& s : layout.observables) truncate_element(obs, s.name, last_step);
    truncate_element(obs, "wall_position", last_step);
  } catch (const Error& e) {
    fail(path, std::string("cannot resume: ") + e.what());
  }
  w.flush();
  if (swmr && H5Fstart_swmr_write(w.file_) < 0) fail(path, "cannot start SWMR writing: " + h5::error_reason());
  return w;
}

TrajectorySummary H5mdWriter::inspect(const std::string& path) {
  h5::silence_errors();
  Id f = h5::open_readonly(path);
  if (!f.valid()) fail(path, "cannot open trajectory: " + h5::open_failure(path));
  TrajectorySummary t;
  Id pos = h5::open_dataset(f, "particles/all/position/value", path);
  const auto dims = h5::shape(pos);
  if (dims.size() != 3 || dims[2] != 3) fail(path, "particles/all/position/value is not (frames, N, 3)");
  t.n = dims[1];
  t.velocities = h5::exists(f, "particles/all/velocity");
  auto steps = [&](const std::string& name) {
    Id d = h5::open_dataset(f, name, path);
    std::vector<std::int64_t> v(rows(d));
    if (!v.empty() && H5Dread(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      fail(path, "cannot read " + name + ": " + h5::error_reason());
    return v;
  };
  t.frame_steps = steps("particles/all/position/step");
  t.thermo_steps = steps("observables/kinetic_energy/step");
  t.config_toml = h5::read_string_dataset(f, "parameters/config", path);
  return t;
}

void H5mdWriter::write_frame(std::int64_t step, double time, const double* x, const double* y, const double* z,
                             const double* vx, const double* vy, const double* vz, double zlo, double zhi) {
  try {
    append_frame(step, time, x, y, z, vx, vy, vz, zlo, zhi);
  } catch (const Error& e) {
    fail(path_, "cannot write the frame of step " + std::to_string(step) + " (" + e.what() + ")");
  }
}

void H5mdWriter::append_frame(std::int64_t step, double time, const double* x, const double* y, const double* z,
                              const double* vx, const double* vy, const double* vz, double zlo, double zhi) {
  const std::size_t n = layout_.n;
  Id all(H5Gopen2(file_, "particles/all", H5P_DEFAULT));
  Id obs(H5Gopen2(file_, "observables", H5P_DEFAULT));
  std::vector<double> buf(3 * n);
  auto interleave = [&](const double* a, const double* b, const double* c) {
    for (std::size_t i = 0; i < n; ++i) {
      buf[3 * i] = a[i];
      buf[3 * i + 1] = b[i];
      buf[3 * i + 2] = c[i];
    }
  };
  interleave(x, y, z);
  append_row(all, "position/value", H5T_NATIVE_DOUBLE, buf.data());
  if (layout_.velocities) {
    interleave(vx, vy, vz);
    append_row(all, "velocity/value", H5T_NATIVE_DOUBLE, buf.data());
  }
  const double walls[2] = {zlo, zhi};
  append_row(obs, "wall_position/value", H5T_NATIVE_DOUBLE, walls);
  flush();
  append_stamp(all, "position", step, time);
  if (layout_.velocities) append_stamp(all, "velocity", step, time);
  append_stamp(obs, "wall_position", step, time);
  flush();
}

void H5mdWriter::write_observables(std::int64_t step, double time, const std::vector<double>& values) {
  try {
    Id obs(H5Gopen2(file_, "observables", H5P_DEFAULT));
    std::size_t k = 0;
    for (const auto& s : layout_.observables) {
      append_row(obs, s.name + "/value", H5T_NATIVE_DOUBLE, values.data() + k);
      k += static_cast<std::size_t>(s.width);
    }
    flush();
    for (const auto& s : layout_.observables) append_stamp(obs, s.name, step, time);
    // On disk before the next checkpoint, which a killed run resumes from:
    // its rows must reach to within one interval of it.
    flush();
  } catch (const Error& e) {
    fail(path_, "cannot write the observables of step " + std::to_string(step) + " (" + e.what() + ")");
  }
}

void H5mdWriter::flush() {
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) fail(path_, "cannot flush: " + h5::error_reason());
}

void H5mdWriter::close() {
  flush();
  h5::close(file_, path_);
}

}  // namespace granvdw
