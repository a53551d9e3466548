#include "granvdw/xdmf_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "granvdw/error.hpp"
#include "granvdw/h5md_reader.hpp"
#include "granvdw/hdf5.hpp"
#include "granvdw/log.hpp"
#include "granvdw/output_file.hpp"

namespace granvdw::xdmf {
namespace fs = std::filesystem;
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string real(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string join(const std::vector<unsigned long long>& v) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k > 0) s += ' ';
    s += std::to_string(v[k]);
  }
  return s;
}

std::string number_type(const Array& a) {
  return std::string("NumberType=\"") + (a.integer ? "Int" : "Float") + "\" Precision=\"" +
         std::to_string(a.precision) + "\"";
}

// The array as a DataItem. A frame slice is a HyperSlab (start, stride,
// count rows) in XDMF 2, which ParaView's Xdmf3 readers leave empty; XDMF 3
// gives it in the heavy-data path, "file:dataset|start:stride:count:dims".
void data_item(std::ostream& o, const Array& a, int version, const std::string& indent) {
  const std::string heavy = "Format=\"HDF\" " + number_type(a) + " Dimensions=\"";
  const std::string source = escape(a.file) + ":" + escape(a.dataset);
  if (a.frame < 0) {
    o << indent << "<DataItem " << heavy << join(a.dims) << "\">" << source << "</DataItem>\n";
    return;
  }
  const std::size_t rank = a.dims.size();
  std::vector<unsigned long long> start(rank, 0), stride(rank, 1), count(a.dims);
  start[0] = static_cast<unsigned long long>(a.frame);
  count[0] = 1;
  const std::vector<unsigned long long> result(a.dims.begin() + 1, a.dims.end());
  if (version >= 3) {
    o << indent << "<DataItem " << heavy << join(result) << "\">" << source << '|' << join(start) << ':' << join(stride)
      << ':' << join(count) << ':' << join(a.dims) << "</DataItem>\n";
    return;
  }
  o << indent << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << join(result) << "\" Type=\"HyperSlab\" "
    << number_type(a) << ">\n"
    << indent << "  <DataItem Dimensions=\"3 " << rank << "\" Format=\"XML\">" << join(start) << ' ' << join(stride)
    << ' ' << join(count) << "</DataItem>\n"
    << indent << "  <DataItem " << heavy << join(a.dims) << "\">" << source << "</DataItem>\n"
    << indent << "</DataItem>\n";
}

void field(std::ostream& o, const std::string& name, double value, const std::string& indent) {
  o << indent << "<Attribute Name=\"" << escape(name) << "\" AttributeType=\"Scalar\" Center=\"Grid\">\n"
    << indent << "  <DataItem Format=\"XML\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"1\">" << real(value)
    << "</DataItem>\n"
    << indent << "</Attribute>\n";
}

void particle_grid(std::ostream& o, const Series& s, const Frame& f) {
  const std::string in = "      ";
  o << "    <Grid Name=\"particles\" GridType=\"Uniform\">\n"
    << in << "<Time Value=\"" << real(f.time) << "\"/>\n"
    << in << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << s.n << "\" NodesPerElement=\"1\"";
  // XDMF 2 readers make the vertex cells themselves; ParaView's Xdmf3
  // readers draw nothing without the connectivity (the particle numbers).
  if (s.version < 3) {
    o << "/>\n";
  } else if (!s.connectivity.dataset.empty()) {
    o << ">\n";
    data_item(o, s.connectivity, s.version, in + "  ");
    o << in << "</Topology>\n";
  } else {
    o << ">\n" << in << "  <DataItem Format=\"XML\" NumberType=\"Int\" Precision=\"8\" Dimensions=\"" << s.n << "\">";
    for (std::size_t i = 0; i < s.n; ++i) o << (i ? " " : "") << i;
    o << "</DataItem>\n" << in << "</Topology>\n";
  }
  o << in << "<Geometry GeometryType=\"XYZ\">\n";
  data_item(o, f.positions, s.version, in + "  ");
  o << in << "</Geometry>\n";
  for (const Attribute& a : f.attributes) {
    o << in << "<Attribute Name=\"" << escape(a.name) << "\" AttributeType=\"" << (a.vector ? "Vector" : "Scalar")
      << "\" Center=\"Node\">\n";
    data_item(o, a.data, s.version, in + "  ");
    o << in << "</Attribute>\n";
  }
  field(o, "step", static_cast<double>(f.step), in);
  field(o, "time", f.time, in);
  field(o, "lx", s.lx, in);
  field(o, "ly", s.ly, in);
  field(o, "zlo", f.zlo, in);
  field(o, "zhi", f.zhi, in);
  o << "    </Grid>\n";
}

// The walls as two rectangles spanning the periodic box.
void wall_grid(std::ostream& o, const Series& s, const Frame& f) {
  const std::string in = "      ";
  o << "    <Grid Name=\"walls\" GridType=\"Uniform\">\n"
    << in << "<Time Value=\"" << real(f.time) << "\"/>\n"
    << in << "<Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"2\">\n"
    << in << "  <DataItem Format=\"XML\" NumberType=\"Int\" Dimensions=\"2 4\">0 1 2 3 4 5 6 7</DataItem>\n"
    << in << "</Topology>\n"
    << in << "<Geometry GeometryType=\"XYZ\">\n"
    << in << "  <DataItem Format=\"XML\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"8 3\">";
  for (const double z : {f.zlo, f.zhi})
    o << "0 0 " << real(z) << ' ' << real(s.lx) << " 0 " << real(z) << ' ' << real(s.lx) << ' ' << real(s.ly) << ' '
      << real(z) << " 0 " << real(s.ly) << ' ' << real(z) << ' ';
  o << "</DataItem>\n"
    << in << "</Geometry>\n"
    << in << "<Attribute Name=\"wall\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
    << in << "  <DataItem Format=\"XML\" NumberType=\"Int\" Dimensions=\"2\">0 1</DataItem>\n"
    << in << "</Attribute>\n"
    << "    </Grid>\n";
}

// The XDMF never replaces a file it points into (`xdmf t.h5 -o t.h5`, a
// trajectory named *.xdmf): its sources, resolved from its own directory.
void refuse_sources(const std::string& path, const Series& s) {
  const fs::path dir = fs::absolute(path).parent_path();
  auto check = [&](const Array& a) {
    std::error_code ec;
    if (!a.file.empty() && fs::equivalent(path, dir / a.file, ec))
      fail(path, "is " + a.file + ", the data this XDMF describes; refusing to overwrite it (choose another -o)");
  };
  for (const Frame& f : s.frames) {
    check(f.positions);
    for (const Attribute& a : f.attributes) check(a.data);
  }
  check(s.connectivity);
}

struct DatasetInfo {
  std::vector<unsigned long long> dims;
  bool integer = false;
  int precision = 8;
};

DatasetInfo inspect(hid_t file, const std::string& dataset, const std::string& path) {
  h5::Id d = h5::open_dataset(file, dataset, path);
  h5::Id type(H5Dget_type(d));
  DatasetInfo info;
  for (const hsize_t n : h5::shape(d)) info.dims.push_back(n);
  info.integer = H5Tget_class(type) == H5T_INTEGER;
  info.precision = static_cast<int>(H5Tget_size(type));
  return info;
}

}  // namespace

void write(const std::string& path, const Series& s) {
  refuse_sources(path, s);
  std::ostringstream o;
  o << "<?xml version=\"1.0\" ?>\n"
    << "<Xdmf Version=\"" << (s.version >= 3 ? "3.0" : "2.0") << "\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
    << "  <Domain>\n";
  if (!s.length_unit.empty()) o << "  <Information Name=\"length_unit\" Value=\"" << escape(s.length_unit) << "\"/>\n";
  for (const auto& [key, value] : s.info)
    o << "  <Information Name=\"" << escape(key) << "\" Value=\"" << escape(value) << "\"/>\n";
  o << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Frame& f : s.frames) particle_grid(o, s, f);
  o << "  </Grid>\n"
    << "  <Grid Name=\"walls\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Frame& f : s.frames) wall_grid(o, s, f);
  o << "  </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";

  io::OutputFile out(path);
  std::FILE* f = out.open_stream();
  const std::string text = o.str();
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const std::string reason = std::strerror(errno);
  if (std::fclose(f) != 0 || !written) fail(path, "cannot write the XDMF file: " + reason);
  out.commit();
}

Series describe_trajectory(const H5mdReader& reader, const std::string& xdmf_path) {
  const std::string& h5_path = reader.path();
  h5::Id file = h5::open_readonly(h5_path);
  if (!file.valid()) fail(h5_path, "cannot open HDF5 file");

  const std::string base = "/particles/" + reader.group();
  const std::string pos = base + "/position/value", vel = base + "/velocity/value";
  Series s;
  s.n = reader.n_particles();
  double scale = 1;
  {
    h5::Id d = h5::open_dataset(file, pos, h5_path);
    if (h5::has_attr(d, "unit")) s.length_unit = h5::read_attr_string(d, "unit");
    scale = unit_scale(s.length_unit, h5_path + ": " + pos);
    if (s.length_unit.empty()) s.length_unit = "reduced";
  }
  const DatasetInfo p = inspect(file, pos, h5_path);
  bool with_velocity = reader.has_velocities();
  DatasetInfo v;
  if (with_velocity) {
    v = inspect(file, vel, h5_path);
    // Only velocities stored at the frames' own steps belong to them.
    const auto steps = h5::read_array(file, base + "/velocity/step", h5_path);
    with_velocity = v.dims[0] >= reader.n_frames() && steps.size() >= reader.n_frames();
    for (std::size_t k = 0; with_velocity && k < reader.n_frames(); ++k)
      with_velocity = static_cast<std::int64_t>(steps[k]) == reader.step(k);
  }

  const fs::path dir = fs::absolute(xdmf_path).parent_path();
  const std::string ref = fs::absolute(h5_path).lexically_relative(dir).generic_string();
  // Identities 0 .. N-1 (granvdw-sim writes them) are the vertex cells: the
  // XDMF points at them once instead of listing N numbers in every frame.
  if (h5::exists(file, base + "/id")) {
    const DatasetInfo id = inspect(file, base + "/id", h5_path);
    if (id.integer && id.dims.size() == 1 && id.dims[0] == s.n) {
      const auto values = h5::read_array_u32(file, base + "/id", h5_path);
      bool identity = true;
      for (std::size_t i = 0; identity && i < values.size(); ++i) identity = values[i] == i;
      if (identity) s.connectivity = {ref, base + "/id", id.dims, -1, true, id.precision};
    }
  }
  s.info = {{"source", fs::path(h5_path).filename().string()}, {"writer", "granvdw"}};
  for (std::size_t k = 0; k < reader.n_frames(); ++k) {
    const Box box = reader.box(k);
    if (k == 0) {
      s.lx = box.lx / scale;
      s.ly = box.ly / scale;
    }
    Frame f;
    f.step = reader.step(k);
    f.time = reader.time(k);
    f.zlo = box.zlo / scale;
    f.zhi = box.zhi / scale;
    f.positions = {ref, pos, p.dims, static_cast<long long>(k), p.integer, p.precision};
    if (with_velocity)
      f.attributes.push_back({"velocity", {ref, vel, v.dims, static_cast<long long>(k), v.integer, v.precision}, true});
    s.frames.push_back(std::move(f));
  }
  return s;
}

std::string path_beside(const std::string& h5_path) {
  const fs::path p(h5_path);
  // RUN.h5 -> RUN.xdmf; any other name gets .xdmf appended, so that RUN.h5md
  // and RUN.h5 do not share one, and a trajectory named RUN.xdmf is not its own.
  return p.extension() == ".h5" ? fs::path(p).replace_extension(".xdmf").string() : h5_path + ".xdmf";
}

namespace {

// A run that writes no frames (output.snapshot_every = 0) has nothing to show.
bool has_frames(const std::string& h5_path) {
  h5::silence_errors();
  h5::Id file = h5::open_readonly(h5_path);
  if (!file.valid() || !h5::exists(file, "particles/all/position/step")) return false;
  h5::Id d(H5Dopen2(file, "particles/all/position/step", H5P_DEFAULT));
  const auto dims = h5::shape(d);
  return !dims.empty() && dims[0] > 0;
}

}  // namespace

void refresh_beside(const std::string& h5_path) {
  const std::string out = path_beside(h5_path);
  try {
    if (!has_frames(h5_path)) return;
    write(out, describe_trajectory(H5mdReader(h5_path), out));
  } catch (const std::exception& e) {
    log::warn(std::string("no ParaView description written: ") + e.what());
  }
}

}  // namespace granvdw::xdmf
