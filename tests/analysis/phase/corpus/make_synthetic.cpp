// Writes the synthetic half of the labelled phase corpus (corpus.csv) as
// small H5MD files, three frames each:
//   phase_corpus_synthetic OUTDIR
// Each state is built from the packings of packings.hpp; its three frames
// differ by thermal jitter (0.003 d: no contact at r_c = 1.01 d breaks) and
// by where the gas particles are. Regenerating gives the same files (fixed
// seeds); the committed ones are what the corpus test reads.
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "analysis/lattices.hpp"
#include "analysis/phase/packings.hpp"
#include "granvdw/h5md_writer.hpp"

namespace granvdw {
namespace {

constexpr double kD = 70e-6;

std::size_t count(double phi, double volume_d3) {
  return static_cast<std::size_t>(packing::volume_fraction_count(phi, volume_d3 * kD * kD * kD, kD));
}

Frame empty_box(double lx, double ly, double lz) {
  Frame f;
  f.diameter = kD;
  f.box = {lx * kD, ly * kD, 0, lz * kD};
  return f;
}

void add_gas(Frame& f, double x0, double x1, double phi, std::mt19937_64& rng) {
  const double lx = x1 > x0 ? x1 - x0 : f.box.lx / kD;
  packing::add_gas(f, {x0 * kD, x1 * kD, f.box.zlo, f.box.zhi}, count(phi, lx * (f.box.ly / kD) * (f.box.lz() / kD)),
                   rng);
}

void shift_x(Frame& f, double dx_d, std::size_t from = 0) {
  for (std::size_t i = from; i < f.size(); ++i) f.x[i] = Box::wrap(f.x[i] + dx_d * kD, f.box.lx);
}

// A jammed random plug of x0..x1 (diameters) at phi over the full gap.
void add_plug(Frame& f, double x0, double x1, double phi, std::uint64_t seed) {
  const double h = f.box.lz() / kD;
  packing::add_jammed(f, {x0 * kD, x1 * kD, f.box.zlo, f.box.zhi}, count(phi, (x1 - x0) * (f.box.ly / kD) * h), seed);
}

// Removes every particle whose index is hit with probability p (a porous,
// loose aggregate from a packing), keeping the order of the rest.
void thin_out(Frame& f, double p, std::mt19937_64& rng) {
  std::bernoulli_distribution hit(p);
  Frame g = f;
  g.x.clear();
  g.y.clear();
  g.z.clear();
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (hit(rng)) continue;
    g.x.push_back(f.x[i]);
    g.y.push_back(f.y[i]);
    g.z.push_back(f.z[i]);
  }
  f = g;
}

Frame crystal(bool fcc, int cx, double lx) {
  const Frame lat = fcc ? lattice::fcc({cx, 7, 5}, kD) : lattice::hcp({cx + 2, 6, 6}, kD);
  return packing::crystal_plug(lat, lx * kD);
}

// One state: its structure from `seed`, a frame's jitter and gas from `frame_seed`.
using Builder = std::function<Frame(std::uint64_t frame_seed)>;

struct Case {
  std::string name;
  Builder build;
};

// Thermal motion of a frame: 0.003 d, no contact at r_c = 1.01 d breaks.
Frame jittered(Frame f, std::uint64_t s) {
  std::mt19937_64 rng(s);
  packing::jitter(f, 0.003 * kD, rng);
  return f;
}

void add_plug_cases(std::vector<Case>& c) {
  // Crystal plugs beside a gas (PC-G): fcc, hcp, off-centre, across x = 0.
  for (const bool fcc : {true, false})
    c.push_back({std::string("syn-") + (fcc ? "fcc" : "hcp") + "-plug-gas", [=](std::uint64_t s) {
                   Frame f = jittered(crystal(fcc, 10, 40), s);
                   std::mt19937_64 rng(s);
                   add_gas(f, 15.2, 39, 0.03, rng);
                   return f;
                 }});
  c.push_back({"syn-fcc-plug-centre-gas", [=](std::uint64_t s) {
                 Frame f = jittered(crystal(true, 10, 40), s);
                 shift_x(f, 13);
                 std::mt19937_64 rng(s);
                 add_gas(f, 28.2, 39, 0.04, rng);
                 add_gas(f, 1, 12, 0.04, rng);
                 return f;
               }});
  c.push_back({"syn-fcc-plug-wrapped-gas", [=](std::uint64_t s) {
                 Frame f = jittered(crystal(true, 10, 40), s);
                 shift_x(f, -7);
                 std::mt19937_64 rng(s);
                 add_gas(f, 8.2, 32, 0.03, rng);
                 return f;
               }});
  // Random close packed plugs beside a gas (RCP-G), two seeds, dilute and
  // denser gas, and one across x = 0.
  for (const std::uint64_t seed : {1, 2})
    c.push_back({"syn-rcp-plug-gas-seed" + std::to_string(seed), [=](std::uint64_t s) {
                   Frame f = empty_box(40, 10, 7);
                   add_plug(f, 0, 14, 0.65, seed);
                   f = jittered(f, s);
                   std::mt19937_64 rng(s);
                   add_gas(f, 15, 39, seed == 1 ? 0.03 : 0.08, rng);
                   return f;
                 }});
  c.push_back({"syn-rcp-plug-wrapped-gas", [=](std::uint64_t s) {
                 Frame f = empty_box(40, 10, 7);
                 add_plug(f, 0, 14, 0.65, 3);
                 f = jittered(f, s);
                 shift_x(f, -6);
                 std::mt19937_64 rng(s);
                 add_gas(f, 9, 33, 0.03, rng);
                 return f;
               }});
  // An RCP plug with a crystal of ~10 % (RCP-G: nuclei) and ~35 % (PC-G).
  for (const int cells : {1, 4})
    c.push_back({"syn-rcp-plug-crystal" + std::to_string(cells == 1 ? 10 : 35) + "-gas", [=](std::uint64_t s) {
                   Frame f = jittered(crystal(true, cells, 44), s);
                   const double end = cells * std::sqrt(2.0) + 0.8;
                   add_plug(f, end, end + (cells == 1 ? 13 : 10), 0.65, 5);
                   std::mt19937_64 rng(s);
                   add_gas(f, end + (cells == 1 ? 14 : 11), 43, 0.03, rng);
                   return f;
                 }});
}

void add_cluster_cases(std::vector<Case>& c) {
  // Clusters (no gas): a compact random packing spanning x, a lone compact
  // aggregate in a tall box, an fcc slab filling x, a loose porous one
  // (a packing with a third of it removed), two aggregates, and a packing
  // that has shaken off 0.5 % of its particles.
  c.push_back({"syn-cluster-spanning", [=](std::uint64_t s) {
                 Frame f = empty_box(20, 10, 9);
                 packing::add_jammed(f, {0, 0, 0, 5 * kD}, count(0.65, 20 * 10 * 5), 3);
                 return jittered(f, s);
               }});
  c.push_back({"syn-cluster-lone-tall-box", [=](std::uint64_t s) {
                 Frame f = empty_box(40, 10, 18.5);
                 packing::add_jammed(f, {12 * kD, 24 * kD, 0, 6 * kD}, count(0.65, 12 * 10 * 6), 5);
                 return jittered(f, s);
               }});
  c.push_back({"syn-cluster-crystal-slab", [=](std::uint64_t s) {
                 Frame f = crystal(true, 10, 10 * std::sqrt(2.0));
                 return jittered(f, s);
               }});
  c.push_back({"syn-cluster-loose", [=](std::uint64_t s) {
                 Frame f = empty_box(40, 10, 7);
                 add_plug(f, 0, 40, 0.64, 7);
                 std::mt19937_64 rng(7);
                 thin_out(f, 0.3, rng);
                 return jittered(f, s);
               }});
  c.push_back({"syn-cluster-two-aggregates", [=](std::uint64_t s) {
                 Frame f = empty_box(40, 10, 7);
                 add_plug(f, 2, 14, 0.65, 8);
                 add_plug(f, 22, 30, 0.65, 9);
                 return jittered(f, s);
               }});
  c.push_back({"syn-cluster-few-evaporated", [=](std::uint64_t s) {
                 Frame f = empty_box(40, 10, 7);
                 add_plug(f, 0, 24, 0.65, 10);
                 f = jittered(f, s);
                 std::mt19937_64 rng(s);
                 add_gas(f, 25, 39, 0.005, rng);
                 return f;
               }});
}

void add_fluid_cases(std::vector<Case>& c) {
  // Homogeneous gases: dilute, at the thesis's phi = 0.16, and with dimers.
  for (const double phi : {0.05, 0.16})
    c.push_back({"syn-gas-phi" + std::string(phi < 0.1 ? "0.05" : "0.16"), [=](std::uint64_t s) {
                   Frame f = empty_box(40, 10, 10);
                   std::mt19937_64 rng(100 + s);
                   add_gas(f, 0, 0, phi, rng);
                   return f;
                 }});
  c.push_back({"syn-gas-dimers", [=](std::uint64_t s) {
                 Frame f = empty_box(40, 10, 10);
                 std::mt19937_64 rng(200 + s);
                 add_gas(f, 0, 0, 0.05, rng);
                 const std::size_t n = f.size();
                 for (std::size_t i = 0; i < n; i += 4) {
                   const double y = Box::wrap(f.y[i] + 1.0 * kD, f.box.ly);
                   bool free = true;
                   for (std::size_t j = 0; j < f.size() && free; ++j) {
                     double dx = f.x[i] - f.x[j], dy = y - f.y[j];
                     const double dz = f.z[i] - f.z[j];
                     f.box.minimum_image(dx, dy);
                     free = j == i || dx * dx + dy * dy + dz * dz >= 1.05 * 1.05 * kD * kD;
                   }
                   if (!free) continue;
                   f.x.push_back(f.x[i]);
                   f.y.push_back(y);
                   f.z.push_back(f.z[i]);
                 }
                 return f;
               }});
  // Homogeneous liquids: dense unjammed random packings filling the box.
  for (const double phi : {0.40, 0.44})
    c.push_back({"syn-liquid-phi" + std::string(phi < 0.42 ? "0.40" : "0.44"), [=](std::uint64_t s) {
                   const double e = 1.03;  // contacts opened to gaps of 0.03 d
                   Frame f = empty_box(30 / e, 6 / e, 7 / e);
                   packing::add_jammed(f, {0, 0, 0, 7 / e * kD}, count(phi, 30 * 6 * 7), 20 + s);
                   packing::expand(f, e);
                   return f;
                 }});
  // The non-cohesive coexistence (L-G): a dense liquid slab beside a gas.
  c.push_back({"syn-liquid-slab-gas", [=](std::uint64_t s) {
                 const double e = 1.03;
                 Frame f = empty_box(40 / e, 10 / e, 7 / e);
                 packing::add_jammed(f, {0, 16 / e * kD, 0, 7 / e * kD}, count(0.42, 16 * 10 * 7), 30 + s);
                 packing::expand(f, e);
                 std::mt19937_64 rng(s);
                 add_gas(f, 17, 39, 0.03, rng);
                 return f;
               }});
  // A gas denser on one side, no dense part: modulated without any phase's evidence.
  c.push_back({"syn-gas-gradient", [=](std::uint64_t s) {
                 Frame f = empty_box(40, 10, 10);
                 std::mt19937_64 rng(300 + s);
                 add_gas(f, 0, 20, 0.12, rng);
                 add_gas(f, 20, 40, 0.02, rng);
                 return f;
               }});
}

std::vector<Case> cases() {
  std::vector<Case> c;
  add_plug_cases(c);
  add_cluster_cases(c);
  add_fluid_cases(c);
  return c;
}

// Frames 0.05 s apart (a frame every 50000 steps of 1e-6 s), positions in
// float32, no velocities, and a configuration that names the diameter and
// the box so that the file describes itself.
void write(const std::string& path, const std::vector<Frame>& frames) {
  const Frame& f0 = frames.front();
  H5mdLayout layout;
  layout.n = f0.size();
  layout.lx = f0.box.lx;
  layout.ly = f0.box.ly;
  layout.lz = f0.box.lz();
  layout.velocities = false;
  char toml[512];
  std::snprintf(toml, sizeof toml,
                "# synthetic corpus state (tests/analysis/phase/corpus)\n[particles]\ndiameter = %.17g\n"
                "[box]\nlx = %.17g\nly = %.17g\nlz = %.17g\n[system]\nn_particles = %zu\n",
                kD, f0.box.lx / kD, f0.box.ly / kD, f0.box.lz() / kD, f0.size());
  layout.config_toml = toml;
  H5mdWriter w = H5mdWriter::create(path, layout, true);
  std::int64_t step = 0;
  for (const Frame& f : frames) {
    if (f.size() != layout.n) throw std::runtime_error(path + ": frames differ in N");
    std::vector<double> z(f.z);
    for (double& zi : z) zi -= f.box.zlo;
    w.write_frame(step, static_cast<double>(step) * 1e-6, f.x.data(), f.y.data(), z.data(), nullptr, nullptr, nullptr,
                  0, f.box.lz());
    step += 50000;
  }
  w.close();
}

}  // namespace
}  // namespace granvdw

int main(int argc, char** argv) {
  using namespace granvdw;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  try {
    for (const Case& c : cases()) {
      std::vector<Frame> frames;
      for (std::uint64_t k = 0; k < 3; ++k) frames.push_back(c.build(1000 + k));
      // Gas placement may differ in count between frames; keep a common N.
      std::size_t n = frames[0].size();
      for (const Frame& f : frames) n = std::min(n, f.size());
      for (Frame& f : frames) {
        f.x.resize(n);
        f.y.resize(n);
        f.z.resize(n);
      }
      write(dir + "/" + c.name + ".h5", frames);
      std::printf("%s: %zu particles\n", c.name.c_str(), n);
    }
    write(dir + "/syn-wave-moving.h5", packing::wave_frames(true));
    write(dir + "/syn-wave-standing.h5", packing::wave_frames(false));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "phase_corpus_synthetic: %s\n", e.what());
    return 1;
  }
  return 0;
}
