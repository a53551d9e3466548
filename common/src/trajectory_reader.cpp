#include "granvdw/trajectory_reader.hpp"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "granvdw/error.hpp"
#include "granvdw/h5md_reader.hpp"
#include "granvdw/lammps_dump_reader.hpp"

namespace granvdw {

Series TrajectoryReader::series(const std::string& name) const {
  fail(path(), "holds no /observables/" + name + " (not an H5MD file)");
}

TrajectoryFormat detect_format(const std::string& path) {
  std::error_code ec;
  // Missing files and directories: the H5MD reader's messages.
  if (!std::filesystem::is_regular_file(path, ec)) return TrajectoryFormat::h5md;
  h5::silence_errors();
  if (H5Fis_hdf5(path.c_str()) > 0) return TrajectoryFormat::h5md;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return TrajectoryFormat::h5md;
  char head[64] = {};
  const int n = gzread(f, head, sizeof head - 1);
  const bool compressed = gzdirect(f) == 0;
  int err = Z_OK;
  const std::string zlib = n < 0 ? gzerror(f, &err) : "";
  gzclose(f);
  const char* start = head;
  while (*start == ' ' || *start == '\n' || *start == '\r' || *start == '\t') ++start;
  if (n > 0 && std::strncmp(start, "ITEM:", 5) == 0) return TrajectoryFormat::lammps_dump;
  if (compressed)
    fail(path, n < 0 ? "gzip-compressed but unreadable (" + zlib + ")"
                     : "gzip-compressed, but not a LAMMPS text dump (which starts with ITEM:) inside");
  fail(path, "not an HDF5 file, nor a LAMMPS text dump (which starts with ITEM:)");
}

std::unique_ptr<TrajectoryReader> open_trajectory(const std::string& path, const ReaderOptions& options) {
  if (detect_format(path) == TrajectoryFormat::lammps_dump) {
    if (!options.group.empty()) fail(path, "--group chooses an H5MD particles group; this is a LAMMPS dump");
    return std::make_unique<LammpsDumpReader>(path, options);
  }
  if (options.length_unit)
    fail(path, "--length-unit is for LAMMPS dumps: an H5MD file states its units (a file without them is read in "
               "diameters with --diameter)");
  return std::make_unique<H5mdReader>(path, options.group, options.diameter, options.walls);
}

void check_and_wrap(const Box& b, std::vector<double>& x, std::vector<double>& y, const std::vector<double>& z,
                    const std::string& where, const std::int64_t* ids) {
  const double tol = 0.05 * b.lz();
  const auto particle = [&](std::size_t i) {
    return ids ? "particle id " + std::to_string(ids[i]) : "particle " + std::to_string(i);
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]))
      fail(where, particle(i) + " has a non-finite coordinate");
    if (z[i] < b.zlo - tol || z[i] > b.zhi + tol)
      fail(where, particle(i) + " at z = " + std::to_string(z[i]) + " lies outside the walls [" +
                      std::to_string(b.zlo) + ", " + std::to_string(b.zhi) + "]");
    x[i] = Box::wrap(x[i], b.lx);
    y[i] = Box::wrap(y[i], b.ly);
  }
}

}  // namespace granvdw
