// Voronoi volumes from the dual of CGAL Delaunay triangulations of the
// particles and their ghosts. V_i is a sum of orthoschemes: for each Delaunay
// cell around particle i and each ordered pair (j, k) of its other vertices,
// the simplex from x_i to the feet of the perpendiculars from x_i on the
// Voronoi face (i, j) and on the Voronoi edge (i, j, k), and on to the
// Voronoi vertex of the cell. Signed by the orientation of the cell's vertices
// in that order, the orthoschemes add up to the cell even where a Delaunay
// cell misses its own circumcentre.
//
// Why the cells come out right: the ideal point set is every particle with
// its periodic images and its mirror images across both walls (which clip the
// cells exactly at the wall planes). A cell built from only part of it
// contains the true cell. A further point cuts it only if it is closer than
// particle i to one of the cell's vertices v, i.e. lies in the ball
// B(v, |v - x_i|), the circumsphere of a Delaunay cell around i. Each slab
// triangulates its particles with the ideal points within a ghost margin, then
// inserts the missing ideal points inside those spheres (1 % wider, for the
// rounding of the circumcentres). That leaves a cell exact: being in the
// widened ball of v is a concave condition on v, so the balls of the vertices
// cover those of every point of the cell, and the smaller cells after the
// insertion have their balls inside the old ones. A cell that is unbounded, or
// whose ball reaches farther than any true cell can, asks for a wider margin
// instead, and so do more missing points than the slab holds (cells cut off by
// a thin ghost layer reach grossly too far). Images are taken as far out as
// the balls reach, several box lengths in a narrow box whose particles leave
// most of it empty.
//
// Every site carries a key that names its particle and image; each Delaunay
// cell's share of a volume is computed from its vertices in key order, and the
// shares add up exactly in fixed point. A cell therefore comes out the same,
// bit for bit, from every triangulation that holds it exactly: the volumes
// depend neither on the slabs nor on the margin nor on the threads.
#include "voronoi/voronoi.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <iomanip>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

using Vec3 = std::array<double, 3>;

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// --- The tessellation seam --------------------------------------------------
// Only this block knows that the cells are plain Voronoi cells. A radical
// (power) tessellation of polydisperse packings replaces it with
// CGAL::Regular_triangulation_3 over Kernel::Weighted_point_3 (weight =
// radius^2) on the Regular_triangulation_{vertex,cell}_base_3 bases, a site()
// that takes the radius, power centres in place of circumcentres in ball(),
// face_foot() and edge_foot(), and balls widened to the reach of the heaviest
// site. The orthoschemes below need nothing else, and their signs allow for a
// particle outside its own power cell.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// Where a further site would cut the Voronoi cells of a Delaunay cell's
// vertices: its circumsphere, 1 % wider. The centre is the cell's dual
// (Voronoi) vertex; a radius of 0 marks a cell not yet measured.
struct Ball {
  Vec3 centre{};
  double radius = 0;
};
// Vertex info: the site's key (see IdealPoints).
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::size_t, Kernel>;
using CellBase = CGAL::Triangulation_cell_base_with_info_3<
    Ball, Kernel, CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Triangulation = CGAL::Delaunay_triangulation_3<
    Kernel, CGAL::Triangulation_data_structure_3<VertexBase, CellBase>>;
using Site = Triangulation::Point;

Site site(const Vec3& p) { return {p[0], p[1], p[2]}; }

Vec3 vec(const Site& p) { return {p.x(), p.y(), p.z()}; }

// The vertices of c in key order, so that rounding does not depend on how
// CGAL happened to number them.
std::array<int, 4> key_order(Triangulation::Cell_handle c) {
  std::array<int, 4> order{0, 1, 2, 3};
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return c->vertex(a)->info() < c->vertex(b)->info(); });
  return order;
}

// Double arithmetic is enough, slivers included: the circumcentre of a nearly
// flat, nearly cocircular cell is misplaced along the axis of its circle, but
// that axis holds the feet on the Voronoi edges of all the cell's facets, so
// the two orthoschemes of each Voronoi face that end at the misplaced vertex
// change by equal and opposite amounts. (The 1 % covers the ball's shift.)
Ball ball(Triangulation::Cell_handle c) {
  const std::array<int, 4> o = key_order(c);
  const Vec3 centre = vec(CGAL::circumcenter(c->vertex(o[0])->point(), c->vertex(o[1])->point(),
                                             c->vertex(o[2])->point(), c->vertex(o[3])->point()));
  double radius = 0;
  for (int m = 0; m < 4; ++m) {
    const Vec3 d = sub(vec(c->vertex(m)->point()), centre);
    radius = std::max(radius, std::sqrt(dot(d, d)));
  }
  return {centre, 1.01 * radius};
}

// The feet of the perpendiculars from the sites on the Voronoi face between
// two of them and on the Voronoi edge of three (sites in key order).
Vec3 face_foot(const Site& a, const Site& b) { return vec(CGAL::midpoint(a, b)); }
Vec3 edge_foot(const Site& a, const Site& b, const Site& c) {
  return vec(CGAL::circumcenter(a, b, c));
}
// -----------------------------------------------------------------------------

struct Positions {
  std::vector<double> x, y, z;
};

// The ideal point set, on a grid of the particles for box queries: every
// particle with its periodic images (shifted by any whole number of box
// lengths) and, with walls, its mirror images across zlo and zhi. Those
// mirrors clip the cells exactly at the wall planes; further reflections are
// never nearer to a point between the walls than the particle itself, so they
// are left out. A site's key holds the particle in its low 32 bits and above
// it the image along x, y and z; a periodic shift s is coded 2s for s >= 0
// and -2s - 1 below, a wall image as 0 (itself), 1 (across zlo), 2 (across
// zhi). The particles themselves have keys below n, and the order of keys
// does not depend on how many images a slab holds.
class IdealPoints {
 public:
  using Key = std::uint64_t;

  IdealPoints(const Positions& r, const Box& box, ZBoundary zb, double cell)
      : r_(r), box_(box), walls_(zb == ZBoundary::walls), n_(r.x.size()) {
    if (n_ >= (std::size_t{1} << kParticleBits))
      fail("VoronoiVolumes", "more than 2^32 particles in one frame");
    for (int d = 0; d < 3; ++d) {
      cells_[d] = std::max(1, static_cast<int>(length_[d] / cell));
      cell_[d] = length_[d] / cells_[d];
    }
    std::vector<std::size_t> cell_of_particle(n_);
    start_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2] + 1, 0);
    for (std::size_t i = 0; i < n_; ++i) {
      const Vec3 p{r.x[i], r.y[i], r.z[i]};
      std::array<int, 3> c{};
      for (int d = 0; d < 3; ++d) c[d] = std::clamp(index(d, p[d]), 0, cells_[d] - 1);
      cell_of_particle[i] = flat(c[0], c[1], c[2]);
      ++start_[cell_of_particle[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    particle_.resize(n_);
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n_; ++i) particle_[fill[cell_of_particle[i]]++] = i;
  }

  std::size_t particles() const { return n_; }
  const Box& box() const { return box_; }
  static std::size_t particle(Key key) { return key & kParticleMask; }
  // 0-26 for the images within one box length (codes 0-2 on every axis), else -1.
  static int near_image(Key key) {
    const Key x = code(key, 0), y = code(key, 1), z = code(key, 2);
    return x <= 2 && y <= 2 && z <= 2 ? static_cast<int>(x + 3 * y + 9 * z) : -1;
  }

  Vec3 position(Key key) const {
    const std::size_t i = particle(key);
    return {map(0, code(key, 0), r_.x[i]), map(1, code(key, 1), r_.y[i]),
            map(2, code(key, 2), r_.z[i])};
  }

  // Whether the keys can name every ideal point in [lo, hi].
  bool holds(const Vec3& lo, const Vec3& hi) const {
    for (int d = 0; d < 3; ++d) {
      if (walls_ && d == 2) continue;  // no ideal points beyond the mirrors
      const double limit = (kMaxShift - 1) * length_[d];
      if (!(lo[d] - origin_[d] > -limit && hi[d] - origin_[d] < limit)) return false;
    }
    return true;
  }

  // f(key, position) for every ideal point in the box [lo, hi] (which holds()).
  template <class F>
  void for_each_in(const Vec3& lo, const Vec3& hi, F&& f) const {
    std::array<std::vector<Image>, 3> images;
    for (int d = 0; d < 3; ++d) images[d] = images_in(d, lo[d], hi[d]);
    for (const Image& iz : images[2])
      for (const Image& iy : images[1])
        for (const Image& ix : images[0]) {
          const Key image = ix.code << kParticleBits | iy.code << (kParticleBits + kCodeBits) |
                            iz.code << (kParticleBits + 2 * kCodeBits);
          for (int cz = iz.first; cz <= iz.last; ++cz)
            for (int cy = iy.first; cy <= iy.last; ++cy)
              for (int cx = ix.first; cx <= ix.last; ++cx) {
                const std::size_t c = flat(cx, cy, cz);
                for (std::size_t m = start_[c]; m < start_[c + 1]; ++m) {
                  const Key key = image | particle_[m];
                  const Vec3 p = position(key);
                  if (p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1] &&
                      p[2] >= lo[2] && p[2] <= hi[2])
                    f(key, p);
                }
              }
        }
  }

 private:
  static constexpr int kParticleBits = 32, kCodeBits = 10;
  static constexpr Key kParticleMask = (Key{1} << kParticleBits) - 1;
  static constexpr double kMaxShift = 1 << (kCodeBits - 1);

  // One image along an axis and the grid cells it can carry into a query.
  struct Image {
    Key code;
    int first, last;
  };

  static Key code(Key key, int d) {
    return key >> (kParticleBits + d * kCodeBits) & ((Key{1} << kCodeBits) - 1);
  }
  // Image codes 0, 1, 2, 3, ... are shifts 0, -1, 1, -2, ...: the halving is exact.
  static double shift(Key code) {
    return code % 2 == 0 ? static_cast<double>(code / 2)          // NOLINT(bugprone-integer-division)
                         : -static_cast<double>((code + 1) / 2);  // NOLINT(bugprone-integer-division)
  }

  // The images along d that can fall into [l, h], with the grid cells whose
  // particles they carry there (a little wider, for the rounding of the
  // preimage).
  std::vector<Image> images_in(int d, double l, double h) const {
    std::vector<Image> out;
    const auto add = [&](Key code, double pl, double ph) {
      const double slack = 1e-9 * (std::abs(origin_[d]) + length_[d]);
      const Image im{code, std::max(0, index(d, pl - slack)),
                     std::min(cells_[d] - 1, index(d, ph + slack))};
      if (im.first <= im.last) out.push_back(im);
    };
    if (walls_ && d == 2) {
      add(0, l, h);
      for (Key k = 1; k <= 2; ++k) {
        const double w = 2 * (k == 1 ? box_.zlo : box_.zhi);
        add(k, w - h, w - l);
      }
      return out;
    }
    const auto lowest = static_cast<long>(std::floor((l - origin_[d]) / length_[d])) - 1;
    const auto highest = static_cast<long>(std::floor((h - origin_[d]) / length_[d])) + 1;
    for (long s = lowest; s <= highest; ++s) {
      const double by = static_cast<double>(s) * length_[d];
      add(s >= 0 ? 2 * static_cast<Key>(s) : 2 * static_cast<Key>(-s) - 1, l - by, h - by);
    }
    return out;
  }

  double map(int d, Key code, double u) const {
    if (code == 0) return u;
    if (walls_ && d == 2) return 2 * (code == 1 ? box_.zlo : box_.zhi) - u;
    return u + shift(code) * length_[d];
  }
  int index(int d, double u) const {
    const double c = std::floor((u - origin_[d]) / cell_[d]);
    return static_cast<int>(std::clamp(c, -2.0, cells_[d] + 1.0));
  }
  std::size_t flat(int cx, int cy, int cz) const {
    return (static_cast<std::size_t>(cz) * cells_[1] + cy) * cells_[0] + cx;
  }

  const Positions& r_;
  Box box_;
  bool walls_;
  std::size_t n_;
  Vec3 origin_{0, 0, box_.zlo}, length_{box_.lx, box_.ly, box_.lz()};
  std::array<int, 3> cells_{};
  Vec3 cell_{};
  std::vector<std::size_t> start_, particle_;  // the particles of each grid cell
};

// The ideal points a slab holds: a bit per particle for each of the 27
// images within one box length, which nearly every slab keeps to, and a set
// of the farther ones.
class HeldImages {
 public:
  explicit HeldImages(std::size_t n) : near_(n, 0) {}
  void insert(IdealPoints::Key key) {
    if (const int b = IdealPoints::near_image(key); b >= 0)
      near_[IdealPoints::particle(key)] |= std::uint32_t{1} << b;
    else
      far_.insert(key);
  }
  bool contains(IdealPoints::Key key) const {
    if (const int b = IdealPoints::near_image(key); b >= 0)
      return near_[IdealPoints::particle(key)] >> b & 1;
    return far_.contains(key);
  }

 private:
  std::vector<std::uint32_t> near_;
  std::unordered_set<IdealPoints::Key> far_;
};

// A range of x and the particles in it.
struct Slab {
  std::size_t index;
  double x0, x1;
  std::vector<std::size_t> particles;
};

// Volumes add up as 128-bit fixed-point numbers, exactly, so that the order
// in which a triangulation lists the cells around a particle does not matter.
__extension__ typedef __int128 Fixed;

// Fixed-point units of 2^-shift m^3, shift = 90 - log2(box volume): shares of
// a cell far below one part in 10^20 are lost, sums stay far below 2^127.
class FixedVolume {
 public:
  explicit FixedVolume(double box_volume) : shift_(90 - std::ilogb(box_volume)) {}
  Fixed to_fixed(double v) const { return static_cast<Fixed>(std::ldexp(v, shift_)); }
  double to_double(Fixed v) const { return std::ldexp(static_cast<double>(v), -shift_); }

 private:
  int shift_;
};

// Adds the shares of c in the Voronoi cells of its own vertices to `sum`.
template <class Own>
void add_orthoschemes(Triangulation::Cell_handle c, Own own, const FixedVolume& fixed,
                      std::vector<Fixed>& sum) {
  const std::array<int, 4> o = key_order(c);
  std::array<const Site*, 4> p{};
  for (int m = 0; m < 4; ++m) p[m] = &c->vertex(o[m])->point();
  std::array<Vec3, 4> edge;  // the foot on the Voronoi edge of the facet opposite m
  for (int m = 0; m < 4; ++m) {
    std::array<const Site*, 3> f{};
    for (int k = 0, q = 0; k < 4; ++k)
      if (k != m) f[q++] = p[k];
    edge[m] = edge_foot(*f[0], *f[1], *f[2]);
  }
  // The sign of a vertex order (CGAL's own is positively oriented).
  const auto parity = [](std::array<int, 4> q) {
    int odd = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) odd ^= q[a] > q[b];
    return odd ? -1.0 : 1.0;
  };
  const double sign = parity(o);
  const Vec3& vertex = c->info().centre;
  for (int i = 0; i < 4; ++i) {
    const Triangulation::Vertex_handle v = c->vertex(o[i]);
    if (!own(v)) continue;
    const Vec3 xi = vec(*p[i]);
    const Vec3 to_vertex = sub(vertex, xi);
    double share = 0;
    for (int j = 0; j < 4; ++j) {
      if (j == i) continue;
      const Vec3 to_face = sub(face_foot(*p[std::min(i, j)], *p[std::max(i, j)]), xi);
      for (int k = 0; k < 4; ++k) {
        if (k == i || k == j) continue;
        const int l = 6 - i - j - k;
        share += parity({i, j, k, l}) * dot(to_face, cross(sub(edge[l], xi), to_vertex));
      }
    }
    sum[v->info()] += fixed.to_fixed(sign * share / 6);
  }
}

// How far beyond the slab the ball reaches (not counting z beyond one wall
// height, where walls leave no ideal points).
double beyond(const Slab& slab, const Box& box, ZBoundary zb, const Ball& b) {
  const Vec3& o = b.centre;
  const double r = b.radius;
  double z = std::max(box.zlo - (o[2] - r), o[2] + r - box.zhi);
  if (zb == ZBoundary::walls) z = std::min(z, box.lz());
  return std::max({slab.x0 - (o[0] - r), o[0] + r - slab.x1, r - o[1], o[1] + r - box.ly, z});
}

struct Attempt {
  bool done = false;  // false: the margin has to grow
  double reach = 0;   // how far beyond the slab the ghosts had to be complete
};

// Adds the volumes of the slab's particles to `volume`, from its particles
// and the ideal points within `margin` of it, completed as the cells require.
Attempt tessellate(const IdealPoints& ideal, ZBoundary zb, const Slab& slab,
                   const std::vector<std::size_t>& slab_of, double margin, double max_margin,
                   const FixedVolume& fixed, std::vector<Fixed>& volume, const std::string& where) {
  const std::size_t n = ideal.particles();
  const Box& box = ideal.box();
  const Vec3 lo{slab.x0 - margin, -margin, box.zlo - margin};
  const Vec3 hi{slab.x1 + margin, box.ly + margin, box.zhi + margin};
  HeldImages held(n);
  std::vector<std::pair<Site, IdealPoints::Key>> sites;
  const auto add = [&](IdealPoints::Key key, const Vec3& p) {
    held.insert(key);
    sites.emplace_back(site(p), key);
  };
  ideal.for_each_in(lo, hi, add);
  // The range constructor sorts the sites along a space-filling curve first.
  Triangulation t(sites.begin(), sites.end());
  const auto coincide = [&] {
    fail(where, "two particles (or a particle and a periodic image) coincide");
  };
  if (t.number_of_vertices() != sites.size()) coincide();
  if (t.dimension() < 3) return {};

  const auto own = [&](Triangulation::Vertex_handle v) {
    return v->info() < n && slab_of[v->info()] == slab.index;
  };
  std::vector<Triangulation::Vertex_handle> hull;
  t.adjacent_vertices(t.infinite_vertex(), std::back_inserter(hull));
  if (std::any_of(hull.begin(), hull.end(), own)) return {};

  // Until no ball around the slab's particles misses a point; the cells that
  // an insertion leaves keep their measure.
  for (;;) {
    sites.clear();
    for (const auto c : t.finite_cell_handles()) {
      if (c->info().radius > 0 ||
          !(own(c->vertex(0)) || own(c->vertex(1)) || own(c->vertex(2)) || own(c->vertex(3))))
        continue;
      const Ball b = c->info() = ball(c);
      const Vec3 blo{b.centre[0] - b.radius, b.centre[1] - b.radius, b.centre[2] - b.radius};
      const Vec3 bhi{b.centre[0] + b.radius, b.centre[1] + b.radius, b.centre[2] + b.radius};
      if (blo[0] >= lo[0] && blo[1] >= lo[1] && blo[2] >= lo[2] && bhi[0] <= hi[0] &&
          bhi[1] <= hi[1] && bhi[2] <= hi[2])
        continue;
      // Balls that far out come from a ghost layer too thin to shape the
      // cells; past max_margin every cell is within its particle's reach.
      if (beyond(slab, box, zb, b) > max_margin) return {};
      if (!ideal.holds(blo, bhi)) fail(where, "Voronoi ghost images beyond 511 box lengths");
      ideal.for_each_in(blo, bhi, [&](IdealPoints::Key key, const Vec3& p) {
        const Vec3 d = sub(p, b.centre);
        if (dot(d, d) <= b.radius * b.radius && !held.contains(key)) add(key, p);
      });
    }
    if (sites.empty()) break;
    if (sites.size() > t.number_of_vertices() && margin < max_margin) return {};
    const std::size_t before = t.number_of_vertices();
    t.insert(sites.begin(), sites.end());
    if (t.number_of_vertices() != before + sites.size()) coincide();
  }
  Attempt out{true, 0};
  for (const auto c : t.finite_cell_handles())
    if (c->info().radius > 0) {  // the cells around the slab's particles
      out.reach = std::max(out.reach, beyond(slab, box, zb, c->info()));
      add_orthoschemes(c, own, fixed, volume);
    }
  return out;
}

// The volumes of the slab's particles, the margin widened until the cells
// close (from `start`, or 1.5 mean spacings of the slab); returns how far
// beyond the slab the ghosts had to be complete.
double slab_volumes(const IdealPoints& ideal, ZBoundary zb, const Slab& slab,
                    const std::vector<std::size_t>& slab_of, double start, double max_margin,
                    const FixedVolume& fixed, std::vector<Fixed>& volume, const std::string& where,
                    double diameter) {
  const Box& box = ideal.box();
  const double spacing = std::cbrt((slab.x1 - slab.x0) * box.ly * box.lz() /
                                   static_cast<double>(slab.particles.size()));
  double margin = std::min(max_margin, start > 0 ? start : 1.5 * spacing);
  for (;;) {
    const Attempt a =
        tessellate(ideal, zb, slab, slab_of, margin, max_margin, fixed, volume, where);
    if (a.done) return std::max(margin, a.reach);
    if (margin >= max_margin) {  // cannot happen: see max_margin in compute()
      std::ostringstream what;
      what << std::setprecision(3) << "Voronoi cells did not close within a ghost margin of "
           << max_margin / diameter << " d";
      fail(where, what.str());
    }
    margin = std::min(max_margin, 2 * margin);
  }
}

// Slabs some twelve mean spacings wide: wide enough that the ghosts at their
// faces stay a minor part of each, narrow enough to share out among threads.
std::size_t slab_count(const Box& box, double spacing) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(box.lx / (12 * spacing)));
}

}  // namespace

void VoronoiVolumes::set_start_margin(double margin) {
  if (!(margin >= 0) || !std::isfinite(margin))
    fail("VoronoiVolumes::set_start_margin", "margin must be finite and >= 0");
  start_margin_ = margin;
}

void VoronoiVolumes::compute(const Frame& frame) {
  const std::string where = "frame step " + std::to_string(frame.step);
  const Box& box = frame.box;
  if (!(frame.diameter > 0)) fail(where, "particle diameter must be positive");
  if (!(box.lx > 0 && box.ly > 0 && box.lz() > 0)) fail(where, "the box has no volume");

  const std::size_t n = frame.size();
  Positions r{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    r.x[i] = Box::wrap(frame.x[i], box.lx);
    r.y[i] = Box::wrap(frame.y[i], box.ly);
    if (z_ == ZBoundary::periodic) {
      r.z[i] = box.zlo + Box::wrap(frame.z[i] - box.zlo, box.lz());
    } else if (frame.z[i] > box.zlo && frame.z[i] < box.zhi) {
      r.z[i] = frame.z[i];
    } else {
      fail(where, "particle " + std::to_string(i) + " is not strictly between the walls");
    }
  }

  volume_.clear();
  phi_loc_.clear();
  margin_ = total_volume_ = 0;
  if (n == 0) return;

  const double spacing = std::cbrt(box.volume() / static_cast<double>(n));
  const IdealPoints ideal(r, box, z_, spacing);
  const std::size_t count = slabs_ > 0 ? slabs_ : slab_count(box, spacing);
  std::vector<Slab> slabs(count);
  for (std::size_t s = 0; s < count; ++s)
    slabs[s] = {s, box.lx * static_cast<double>(s) / static_cast<double>(count),
                box.lx * static_cast<double>(s + 1) / static_cast<double>(count), {}};
  std::vector<std::size_t> slab_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    slab_of[i] = std::min(count - 1, static_cast<std::size_t>(r.x[i] / box.lx * count));
    slabs[slab_of[i]].particles.push_back(i);
  }

  // A particle's own images bound its cell to within half a box edge in x
  // and y, the walls (or images) in z, so to within R; each circumsphere of
  // the cell lies within 2R, 2.02R once widened. Ghosts complete to that
  // margin leave every cell exact at the first triangulation.
  const double R = std::sqrt(box.lx * box.lx / 4 + box.ly * box.ly / 4 + box.lz() * box.lz());
  const double max_margin = 2.1 * R;
  // The most crowded slabs first, to share them out evenly.
  std::vector<std::size_t> order(count);
  for (std::size_t s = 0; s < count; ++s) order[s] = s;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return slabs[a].particles.size() > slabs[b].particles.size();
  });
  const FixedVolume fixed(box.volume());
  std::vector<Fixed> volume(n, 0);
  std::vector<double> reach(count, 0);
  std::vector<std::exception_ptr> error(count);
  // Each slab writes the volumes of its own particles only.
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t s = order[k];
    if (slabs[s].particles.empty()) continue;
    try {
      reach[s] = slab_volumes(ideal, z_, slabs[s], slab_of, start_margin_, max_margin, fixed,
                              volume, where, frame.diameter);
    } catch (...) {
      error[s] = std::current_exception();
    }
  }
  for (const auto& e : error)
    if (e) std::rethrow_exception(e);
  margin_ = *std::max_element(reach.begin(), reach.end());

  const double sphere = std::numbers::pi / 6 * std::pow(frame.diameter, 3);
  volume_.resize(n);
  phi_loc_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    volume_[i] = fixed.to_double(volume[i]);
    phi_loc_[i] = sphere / volume_[i];
    total_volume_ += volume_[i];
  }
}

}  // namespace granvdw
