// granvdw-analyze xdmf: an XDMF description of a trajectory for ParaView
// (which reads no H5MD), and with --particles an HDF5 file of the per-particle
// values of the selected frames (q6, phi_loc, xi, cluster, ...) with its own
// XDMF, so that ParaView can colour the particles by them.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "frame_selection.hpp"
#include "granvdw/error.hpp"
#include "granvdw/h5md_reader.hpp"
#include "granvdw/xdmf_writer.hpp"
#include "io/extended_xyz.hpp"
#include "io/results_file.hpp"
#include "options.hpp"
#include "particle_fields.hpp"
#include "trajectory_input.hpp"

namespace granvdw {
namespace {

struct XdmfOptions {
  InputOptions input;
  std::string output;     // the XDMF; default beside the trajectory or the particles file
  std::string particles;  // HDF5 of per-particle values; empty: trajectory only
  bool xdmf2 = false;
};

// Keeps the XDMF's frames to the selection.
xdmf::Series selected(xdmf::Series all, const std::vector<std::size_t>& frames) {
  std::vector<xdmf::Frame> kept;
  for (const std::size_t k : frames) kept.push_back(all.frames.at(k));
  all.frames = std::move(kept);
  return all;
}

void write_particles(const XdmfOptions& o, const std::string& xdmf_path) {
  const TrajectoryInput input(o.input);
  const auto fields = particle_fields().subspan(3);
  const std::string ref = std::filesystem::absolute(o.particles)
                              .lexically_relative(std::filesystem::absolute(xdmf_path).parent_path())
                              .generic_string();
  // SI unless the trajectory's lengths have no unit (reduced units stay so).
  const bool si = !input.reader().reduced_units();
  const std::string metre = si ? "m" : "1", metre_per_second = si ? "m s-1" : "1";
  io::ResultsFile out(o.particles);
  out.attribute("/", "source", input.path());
  out.attribute("/", "length_unit", si ? std::string("m") : std::string("reduced"));
  xdmf::Series s;
  s.n = input.reader().n_particles();
  s.length_unit = si ? "m" : "reduced";
  s.info = {{"source", std::filesystem::path(input.path()).filename().string()}, {"writer", "granvdw-analyze"}};
  const bool with_velocity = input.reader().has_velocities();
  const auto n = static_cast<unsigned long long>(s.n);
  {
    std::vector<std::int64_t> ids(s.n);
    for (std::size_t i = 0; i < s.n; ++i) ids[i] = static_cast<std::int64_t>(i);
    out.write("/connectivity", std::span<const std::int64_t>(ids), "1", "particle numbers: the vertex cells");
    s.connectivity = {ref, "/connectivity", {n}, -1, true, 8};
  }
  input.analyse([&](std::size_t index, const Frame& frame, const FrameAnalysis& analysis) {
    const std::string g = "/frames/" + std::to_string(index);
    s.lx = frame.box.lx;
    s.ly = frame.box.ly;
    xdmf::Frame f;
    f.step = frame.step;
    f.time = frame.time;
    f.zlo = frame.box.zlo;
    f.zhi = frame.box.zhi;
    std::vector<double> xyz(3 * frame.size());
    for (std::size_t i = 0; i < frame.size(); ++i) {
      xyz[3 * i] = frame.x[i];
      xyz[3 * i + 1] = frame.y[i];
      xyz[3 * i + 2] = frame.z[i];
    }
    out.write(g + "/position", std::span<const double>(xyz), metre, "positions (x, y wrapped)", {n, 3});
    f.positions = {ref, g + "/position", {n, 3}, -1, false, 8};
    if (with_velocity) {
      std::vector<double> vx, vy, vz;
      input.reader().velocities(index, vx, vy, vz);
      for (std::size_t i = 0; i < frame.size(); ++i) {
        xyz[3 * i] = vx[i];
        xyz[3 * i + 1] = vy[i];
        xyz[3 * i + 2] = vz[i];
      }
      out.write(g + "/velocity", std::span<const double>(xyz), metre_per_second, "velocities", {n, 3});
      f.attributes.push_back({"velocity", {ref, g + "/velocity", {n, 3}, -1, false, 8}, true});
    }
    for (const ParticleField& field : fields) {
      const std::string name = io::xyz_name(field.name), path = g + "/" + name;
      if (field.integer) {
        std::vector<std::int64_t> v(frame.size());
        for (std::size_t i = 0; i < frame.size(); ++i)
          v[i] = static_cast<std::int64_t>(field.value(frame, analysis, i));
        out.write(path, std::span<const std::int64_t>(v), field.unit, field.description);
      } else {
        std::vector<double> v(frame.size());
        for (std::size_t i = 0; i < frame.size(); ++i) v[i] = field.value(frame, analysis, i);
        const std::string unit = !si && std::string(field.unit) == "m3" ? "1" : field.unit;
        out.write(path, std::span<const double>(v), unit, field.description);
      }
      f.attributes.push_back({name, {ref, path, {n}, -1, field.integer, 8}, false});
    }
    out.attribute(g, "step", frame.step);
    out.attribute(g, "time", frame.time);
    out.attribute(g, "zlo", frame.box.zlo);
    out.attribute(g, "zhi", frame.box.zhi);
    s.frames.push_back(std::move(f));
  });
  out.close();
  xdmf::write(xdmf_path, s);
}

void run_xdmf(XdmfOptions o) {
  if (!o.particles.empty()) {
    write_particles(o, o.output.empty() ? xdmf::path_beside(o.particles) : o.output);
    return;
  }
  const std::string out = o.output.empty() ? xdmf::path_beside(o.input.path) : o.output;
  if (detect_format(o.input.path) != TrajectoryFormat::h5md)
    fail(o.input.path,
         "is not HDF5: the XDMF of a trajectory points into its HDF5 datasets. With --particles FILE "
         "the positions and per-particle values go to FILE, which the XDMF then describes");
  const ReaderOptions how = reader_options(o.input);
  const H5mdReader reader(o.input.path, how.group, how.diameter, how.walls);
  std::vector<std::size_t> frames;
  try {
    frames = select_frames(o.input.frames, reader.n_frames());
  } catch (const Error& e) {
    fail(o.input.path, e.what());
  }
  xdmf::Series s = selected(xdmf::describe_trajectory(reader, out), frames);
  s.version = o.xdmf2 ? 2 : 3;
  xdmf::write(out, s);
}

}  // namespace

void add_xdmf_command(CLI::App& app) {
  auto o = std::make_shared<XdmfOptions>();
  o->input.frames = ":";
  CLI::App* cmd = app.add_subcommand(
      "xdmf", "an XDMF file over the trajectory for ParaView; with --particles, the per-particle values too");
  add_input_options(*cmd, o->input);
  cmd->add_option("-o,--output", o->output,
                  "XDMF file to write (default: RUN.xdmf beside the trajectory, or beside the --particles file)");
  cmd->add_option("--particles", o->particles,
                  "also analyse the selected frames and write their per-particle values (coordination, q6, "
                  "xi, cluster, phi_loc, ...) to this HDF5 file; the XDMF then describes it");
  cmd->add_flag("--xdmf2", o->xdmf2,
                "XDMF 2 hyperslabs for ParaView's \"XDMF Reader\" and VisIt (default XDMF 3, for ParaView's "
                "Xdmf3 readers, which pvpython's OpenDataFile picks)");
  cmd->callback([o] { run_xdmf(*o); });
}

}  // namespace granvdw
