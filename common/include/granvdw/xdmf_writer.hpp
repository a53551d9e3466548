#pragma once
// XDMF 3 (XML) descriptions of particle data held in HDF5 files, for
// ParaView and VisIt, which have no H5MD reader: a temporal collection of
// point grids (Polyvertex topology) with their per-particle attributes, the
// box and wall planes of each frame as field data (Center="Grid"), and a
// second temporal collection with the two walls as rectangles. The heavy
// data stays in the HDF5 file; the XDMF only points into it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "granvdw/h5md_reader.hpp"

namespace granvdw::xdmf {

// One HDF5 dataset, or with `frame` >= 0 the slice [frame] of a dataset
// whose first axis counts frames.
struct Array {
  std::string file;                 // as written into the XDMF: relative to it
  std::string dataset;              // absolute path inside the file
  std::vector<unsigned long long> dims;  // of the whole dataset
  long long frame = -1;
  bool integer = false;
  int precision = 8;  // bytes
};

struct Attribute {
  std::string name;
  Array data;
  bool vector = false;  // [N, 3]; else [N]
};

struct Frame {
  std::int64_t step = 0;
  double time = 0;
  double zlo = 0, zhi = 0;  // wall planes, in the length unit of the positions
  Array positions;          // [N, 3]
  std::vector<Attribute> attributes;
};

struct Series {
  int version = 3;            // 3: ParaView's Xdmf3 readers; 2: its "XDMF Reader" and VisIt
  std::size_t n = 0;
  double lx = 0, ly = 0;      // periodic edges, length unit of the positions
  std::string length_unit;    // as stored ("m"; "" for reduced units)
  std::vector<std::pair<std::string, std::string>> info;  // <Information> of the domain
  std::vector<Frame> frames;
  // [N] integers 0 .. N-1 for the vertex cells (XDMF 3); without it they are
  // written inline in every frame.
  Array connectivity;
};

// Writes `path` whole through io::OutputFile (a unique temporary beside it,
// renamed when complete, so a reader never sees half a file; never over an
// input of the command or a file the series points into); throws
// granvdw::Error naming the file and the reason.
void write(const std::string& path, const Series& series);

// The XDMF of an H5MD trajectory: every complete frame, positions and (when
// stored at the same steps) velocities of the reader's particles group, read
// in place from the file.
Series describe_trajectory(const H5mdReader& reader, const std::string& xdmf_path);

// RUN.h5 -> RUN.xdmf; any other name gets .xdmf appended (RUN.h5md.xdmf).
std::string path_beside(const std::string& h5_path);

// Writes path_beside(h5_path) for the trajectory; a failure is a warning,
// not an error: the trajectory itself is intact. For the simulator.
void refresh_beside(const std::string& h5_path);

}  // namespace granvdw::xdmf
