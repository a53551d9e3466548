#pragma once
// Writes one run as an H5MD 1.1 file: /h5md, /particles/all/{box,position,
// velocity}, /observables/* time series and /parameters. The file is written
// in HDF5 SWMR mode and flushed after every frame, so SWMR readers follow a
// running run, and a killed one stays readable.
#include <cstdint>
#include <string>
#include <vector>

#include "granvdw/hdf5.hpp"

namespace granvdw {

struct SeriesSpec {
  std::string name, unit;
  int width = 1;  // values per row
};

struct H5mdLayout {
  std::size_t n = 0;
  double lx = 0, ly = 0, lz = 0;  // m; lz is the wall gap
  bool velocities = true;
  bool double_precision = false;
  std::string config_toml;  // resolved configuration, stored in /parameters
  // Quantities derived from it (U0, the dashpots and the restitutions they
  // give, ...), stored as attributes of /parameters/derived so that a reader
  // need not re-derive the model: name, value, unit.
  struct Derived {
    std::string name;
    double value;
    std::string unit;
  };
  std::vector<Derived> derived;
  std::string damping_mass;  // /parameters/derived damping_mass, when given
  std::vector<SeriesSpec> observables;
};

// What a resumed run must agree with, read without changing the file.
struct TrajectorySummary {
  std::size_t n = 0;  // particles per frame
  bool velocities = false;
  std::vector<std::int64_t> frame_steps;   // /particles/all/position/step
  std::vector<std::int64_t> thermo_steps;  // /observables/kinetic_energy/step
  std::string config_toml;                 // /parameters/config
};

// Every HDF5 call's result is checked: a failure (a full disk) throws
// "path: what (reason)" at once instead of writing on into a broken file.
class H5mdWriter {
 public:
  // Fails if `path` exists unless `overwrite`, and never replaces a file
  // another process holds open (HDF5 file lock). Written under PATH.tmp and
  // renamed, so an existing file is replaced, not truncated.
  static H5mdWriter create(const std::string& path, const H5mdLayout& layout, bool overwrite);
  // Reopens a run for appending; drops rows written after `last_step`.
  static H5mdWriter append(const std::string& path, const H5mdLayout& layout, std::int64_t last_step);
  static TrajectorySummary inspect(const std::string& path);

  void write_frame(std::int64_t step, double time, const double* x, const double* y, const double* z, const double* vx,
                   const double* vy, const double* vz, double zlo, double zhi);
  // One row of every observable, in layout order (width values each).
  void write_observables(std::int64_t step, double time, const std::vector<double>& values);
  void flush();
  void close();  // flush and close, results checked
  const std::string& path() const { return path_; }

 private:
  H5mdWriter() = default;
  void build();
  void append_frame(std::int64_t step, double time, const double* x, const double* y, const double* z, const double* vx,
                    const double* vy, const double* vz, double zlo, double zhi);
  std::string path_;
  H5mdLayout layout_;
  h5::Id file_;
};

}  // namespace granvdw
