#include "checkpoint.hpp"

#include <cstdio>
#include <filesystem>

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

}  // namespace

std::string checkpoint_path(const std::string& trajectory) { return trajectory + ".ckpt"; }

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  h5::silence_errors();
  const std::string tmp = path + ".tmp";
  {
    h5::Id f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    if (!f.valid()) fail(tmp, "cannot create checkpoint file");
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
    if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) fail(tmp, "cannot flush checkpoint");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail(path, "cannot replace checkpoint: " + ec.message());
}

Checkpoint read_checkpoint(const std::string& path) {
  h5::silence_errors();
  if (!std::filesystem::exists(path)) fail(path, "no checkpoint to resume from");
  h5::Id f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!f.valid()) fail(path, "cannot open checkpoint");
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
  for (const auto& fld : kFields)
    if ((c.state.*fld.member).size() != n) fail(path, std::string("dataset ") + fld.name + " has the wrong length");
  if (c.state.id.size() != n) fail(path, "dataset id has the wrong length");
  return c;
}

}  // namespace granvdw
