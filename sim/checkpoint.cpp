#include "checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "drive.hpp"
#include "granvdw/error.hpp"
#include "granvdw/hdf5.hpp"
#include "granvdw/version.hpp"

namespace granvdw {
namespace {

struct Field {
  const char* name;
  std::vector<double> State::*member;
};
constexpr Field kFields[] = {
    {"x", &State::x},   {"y", &State::y},   {"z", &State::z},   {"vx", &State::vx},
    {"vy", &State::vy}, {"vz", &State::vz}, {"ax", &State::ax}, {"ay", &State::ay},
    {"az", &State::az}, {"dissipated", &State::dissipated},     {"wall_work", &State::wall_work},
};

// The whole checkpoint as an HDF5 file image, built by the in-memory (core)
// driver: HDF5 never writes to disk here, so a full disk is met by our own
// write(2) with its errno, not inside the library.
std::vector<char> file_image(const Checkpoint& c) {
  h5::Id fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_fapl_core(fapl, 1 << 20, 0);
  h5::Id f(H5Fcreate("checkpoint-in-memory", H5F_ACC_TRUNC, H5P_DEFAULT, fapl));
  if (!f.valid()) fail("checkpoint", "cannot build in memory: " + h5::error_reason());
  const hsize_t n = c.state.size();
  for (const auto& fld : kFields) h5::write_array(f, fld.name, c.state.*fld.member, {n});
  h5::write_array(f, "id", c.state.id);
  h5::write_array(f, "ref_x", c.ref_x, {c.ref_x.size()});
  h5::write_array(f, "ref_y", c.ref_y, {c.ref_y.size()});
  h5::write_array(f, "ref_z", c.ref_z, {c.ref_z.size()});
  h5::write_attr(f, "step", c.state.step);
  h5::write_attr(f, "version", std::string(kVersion));
  h5::write_string_dataset(f, "config", c.config_toml);
  h5::write_string_dataset(f, "rng_state", c.rng_state);
  if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) fail("checkpoint", "cannot build in memory: " + h5::error_reason());
  const ssize_t size = H5Fget_file_image(f, nullptr, 0);
  std::vector<char> image(size > 0 ? static_cast<std::size_t>(size) : 0);
  if (size <= 0 || H5Fget_file_image(f, image.data(), image.size()) != size)
    fail("checkpoint", "cannot build in memory: " + h5::error_reason());
  h5::close(f, "checkpoint (in memory)");
  return image;
}

void write_file(const std::string& path, const std::vector<char>& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, std::string("cannot create: ") + std::strerror(errno));
  std::size_t done = 0;
  int err = 0;
  while (done < bytes.size() && err == 0) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0 && errno != EINTR) err = errno;
    if (w > 0) done += static_cast<std::size_t>(w);
  }
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    ::unlink(path.c_str());
    fail(path, std::string("cannot write: ") + std::strerror(err));
  }
}

std::string particle(const Checkpoint& c, std::size_t k) { return "particle " + std::to_string(c.state.id[k]); }

}  // namespace

std::string checkpoint_path(const std::string& trajectory) { return trajectory + ".ckpt"; }

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  h5::silence_errors();
  const std::string tmp = path + ".tmp";
  try {
    write_file(tmp, file_image(c));
  } catch (const Error& e) {
    fail(path, std::string("cannot write checkpoint (") + e.what() + ")");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    fail(path, "cannot replace checkpoint: " + ec.message());
  }
}

Checkpoint read_checkpoint(const std::string& path) {
  h5::silence_errors();
  if (!std::filesystem::exists(path)) fail(path, "no checkpoint to resume from");
  h5::Id f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f.valid()) fail(path, "cannot open checkpoint: " + h5::open_failure(path));
  Checkpoint c;
  for (const auto& fld : kFields) c.state.*fld.member = h5::read_array(f, fld.name, path);
  c.state.id = h5::read_array_u32(f, "id", path);
  c.ref_x = h5::read_array(f, "ref_x", path);
  c.ref_y = h5::read_array(f, "ref_y", path);
  c.ref_z = h5::read_array(f, "ref_z", path);
  h5::Id a(H5Aopen(f, "step", H5P_DEFAULT));
  if (!a.valid() || H5Aread(a, H5T_NATIVE_INT64, &c.state.step) < 0) fail(path, "missing step attribute");
  c.config_toml = h5::read_string_dataset(f, "config", path);
  c.rng_state = h5::read_string_dataset(f, "rng_state", path);
  const std::size_t n = c.state.x.size();
  if (n == 0) fail(path, "holds no particles");
  for (const auto& fld : kFields)
    if ((c.state.*fld.member).size() != n)
      fail(path, std::string("dataset ") + fld.name + " has " + std::to_string((c.state.*fld.member).size()) +
                     " values, x has " + std::to_string(n));
  if (c.state.id.size() != n)
    fail(path, "dataset id has " + std::to_string(c.state.id.size()) + " values, x has " + std::to_string(n));
  for (const auto& [name, v] : {std::pair{"ref_x", &c.ref_x}, {"ref_y", &c.ref_y}, {"ref_z", &c.ref_z}})
    if (v->size() != n)
      fail(path, std::string("dataset ") + name + " has " + std::to_string(v->size()) + " values, x has " +
                     std::to_string(n));
  return c;
}

void validate_checkpoint(const std::string& path, const Checkpoint& c, const Params& p, std::int64_t last_step) {
  const State& s = c.state;
  const std::size_t n = s.size();
  if (s.step < 0) fail(path, "step " + std::to_string(s.step) + " is negative");
  if (s.step > last_step)
    fail(path, "is at step " + std::to_string(s.step) + ", beyond run.steps = " + std::to_string(last_step));
  std::vector<std::size_t> slot(n, n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t id = s.id[k];
    if (id >= n)
      fail(path, "particle id " + std::to_string(id) + " at slot " + std::to_string(k) + " is out of range 0.." +
                     std::to_string(n - 1));
    if (slot[id] != n)
      fail(path, "particle id " + std::to_string(id) + " appears twice (slots " + std::to_string(slot[id]) +
                     " and " + std::to_string(k) + "); ids must be a permutation of 0.." + std::to_string(n - 1));
    slot[id] = k;
  }  // n distinct ids below n: none is missing
  const auto fields = s.fields();
  const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az", "dissipated", "wall_work"};
  for (std::size_t f = 0; f < fields.size(); ++f)
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isfinite((*fields[f])[k]))
        fail(path, particle(c, k) + " has a non-finite " + names[f] + " (" + std::to_string((*fields[f])[k]) + ")");
  for (const auto& [name, v] : {std::pair{"ref_x", &c.ref_x}, {"ref_y", &c.ref_y}, {"ref_z", &c.ref_z}})
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isfinite((*v)[k])) fail(path, particle(c, k) + " has a non-finite " + name);
  const Drive drive{p.drive.amplitude, p.drive.omega, p.slab.L};
  const double t = static_cast<double>(s.step) * p.run.dt;
  const double margin = (0.5 - kMaxOverlap) * p.particles.d;
  const double lo = drive.bottom(t) + margin, hi = drive.top(t) - margin;
  char buf[256];
  for (std::size_t k = 0; k < n; ++k) {
    // x and y are wrapped into [0, l); rounding may give l itself.
    if (s.x[k] < 0 || s.x[k] > p.slab.lx || s.y[k] < 0 || s.y[k] > p.slab.ly) {
      std::snprintf(buf, sizeof buf, " at (x, y) = (%.6g, %.6g) m is outside the box [0, %.6g] x [0, %.6g] m",
                    s.x[k], s.y[k], p.slab.lx, p.slab.ly);
      fail(path, particle(c, k) + buf);
    }
    if (s.z[k] < lo || s.z[k] > hi) {
      std::snprintf(buf, sizeof buf,
                    " at z = %.6g m is outside the walls at step %lld (centres within [%.6g, %.6g] m, i.e. at most "
                    "%.2g d into a wall)",
                    s.z[k], static_cast<long long>(s.step), lo, hi, kMaxOverlap);
      fail(path, particle(c, k) + buf);
    }
  }
}

}  // namespace granvdw
