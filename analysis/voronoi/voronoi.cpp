// Voronoi volumes from the dual of a CGAL Delaunay triangulation of the
// particles and their ghosts: the face between particles i and j is the
// polygon of the circumcentres of the Delaunay cells around the edge (i, j),
// and V_i is the sum of the pyramids from particle i over its faces.
//
// Why the cells come out right: a cell built from only part of the ideal point
// set (all periodic images, plus the mirror images across both walls, which
// clip the cells exactly at the wall planes) contains the true cell. A further
// point cuts it only if it is closer than particle i to one of the cell's
// vertices, i.e. lies inside the circumsphere of a Delaunay cell around i
// (each inside the ball of radius 2 R_i, R_i the farthest vertex). Once the
// ghosts cover all those spheres the cell is exact; otherwise the margin grows
// and the frame is redone. Cells only shrink as ghosts are added, so the
// margin measured on a failed pass is enough for the next.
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
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

using Vec3 = std::array<double, 3>;

// --- The tessellation seam --------------------------------------------------
// Only this block knows that the cells are plain Voronoi cells. A radical
// (power) tessellation of polydisperse packings replaces it with
// CGAL::Regular_triangulation_3 over Kernel::Weighted_point_3 (weight =
// radius^2) on the Regular_triangulation_{vertex,cell}_base_3 bases, a site()
// that takes the radius, and the weighted circumcentre (power centre) as
// dual_vertex(); margin_needed() would then widen each circumsphere to the
// reach of the heaviest site. The assembly below measures each pyramid's
// height from its own particle to the face rather than assuming that the face
// bisects the edge, so it serves both diagrams unchanged.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// Vertex info: index into the site list, real particles first.
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::size_t, Kernel>;
// Cell info: its dual (Voronoi) vertex, computed once per frame.
using CellBase = CGAL::Triangulation_cell_base_with_info_3<
    Vec3, Kernel, CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using Triangulation = CGAL::Delaunay_triangulation_3<
    Kernel, CGAL::Triangulation_data_structure_3<VertexBase, CellBase>>;
using Site = Triangulation::Point;

Site site(double x, double y, double z) { return {x, y, z}; }

Vec3 position(Triangulation::Vertex_handle v) {
  const Site& p = v->point();
  return {p.x(), p.y(), p.z()};
}

// Double arithmetic is enough, slivers included: the circumcentre of a nearly
// flat, nearly cocircular cell is misplaced along the axis of its circle, but
// the neighbouring vertices of every face through it lie on that axis too, and
// the face normals are perpendicular to it, so areas and heights do not change.
Vec3 dual_vertex(Triangulation::Cell_handle c) {
  // In site order, so that rounding does not depend on how CGAL happened to
  // number the vertices of the cell.
  std::array<Triangulation::Vertex_handle, 4> v{c->vertex(0), c->vertex(1), c->vertex(2),
                                                c->vertex(3)};
  std::sort(v.begin(), v.end(), [](auto a, auto b) { return a->info() < b->info(); });
  const Site o = CGAL::circumcenter(v[0]->point(), v[1]->point(), v[2]->point(), v[3]->point());
  return {o.x(), o.y(), o.z()};
}
// -----------------------------------------------------------------------------

struct Positions {
  std::vector<double> x, y, z;
};

// The real particles (site i = particle i), then each periodic image and wall
// mirror image that lies within `margin` of the box. margin <= lx, ly (and lz
// when periodic in z), so one image on each side is enough.
std::vector<std::pair<Site, std::size_t>> sites(const Positions& r, const Box& box, ZBoundary zb,
                                                double margin) {
  const std::size_t n = r.x.size();
  std::vector<std::pair<Site, std::size_t>> out;
  out.reserve(4 * n);
  for (std::size_t i = 0; i < n; ++i) out.emplace_back(site(r.x[i], r.y[i], r.z[i]), i);

  const auto inside = [margin](double u, double lo, double hi) {
    return u >= lo - margin && u <= hi + margin;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<double, 3> zs =
        zb == ZBoundary::walls
            ? std::array{r.z[i], 2 * box.zlo - r.z[i], 2 * box.zhi - r.z[i]}
            : std::array{r.z[i], r.z[i] - box.lz(), r.z[i] + box.lz()};
    for (int a = -1; a <= 1; ++a) {
      const double x = r.x[i] + a * box.lx;
      if (!inside(x, 0, box.lx)) continue;
      for (int b = -1; b <= 1; ++b) {
        const double y = r.y[i] + b * box.ly;
        if (!inside(y, 0, box.ly)) continue;
        for (std::size_t k = 0; k < zs.size(); ++k) {
          if ((a == 0 && b == 0 && k == 0) || !inside(zs[k], box.zlo, box.zhi)) continue;
          out.emplace_back(site(x, y, zs[k]), out.size());
        }
      }
    }
  }
  return out;
}

// A Delaunay edge with its end sites in increasing order. (CGAL's own edge
// iterator, and the cell an Edge starts from, follow cell addresses, which
// differ from run to run.)
struct SiteEdge {
  Triangulation::Vertex_handle i, j;
  Triangulation::Cell_handle cell;  // any cell around the edge
};

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The pyramids from sites i and j over their common face, the polygon of the
// dual vertices of the cells around the edge.
std::pair<double, double> pyramids(const Triangulation& t, const SiteEdge& e) {
  // The polygon starts at the cell whose two other sites come first, so that
  // its rounding is the same in every run.
  const auto others = [&](Triangulation::Cell_handle c) {
    std::array<std::size_t, 2> key{};
    std::size_t k = 0;
    for (int m = 0; m < 4; ++m)
      if (c->vertex(m) != e.i && c->vertex(m) != e.j) key[k++] = c->vertex(m)->info();
    return std::pair(std::min(key[0], key[1]), std::max(key[0], key[1]));
  };
  auto cell = t.incident_cells(e.cell, e.cell->index(e.i), e.cell->index(e.j));
  Triangulation::Cell_handle start = cell;
  auto first_key = others(start);
  const auto end = cell;
  while (++cell != end)
    if (const auto key = others(cell); key < first_key) start = cell, first_key = key;

  Vec3 first{}, previous{}, area2{}, centroid{};
  std::size_t count = 0;
  cell = t.incident_cells(start, start->index(e.i), start->index(e.j));
  do {
    const Vec3& v = Triangulation::Cell_handle(cell)->info();
    if (count == 0) first = v;
    if (count >= 2) {
      const Vec3 w = cross(sub(previous, first), sub(v, first));
      for (int k = 0; k < 3; ++k) area2[k] += w[k];
    }
    for (int k = 0; k < 3; ++k) centroid[k] += v[k];
    previous = v;
    ++count;
  } while (Triangulation::Cell_handle(++cell) != start);
  for (double& u : centroid) u /= static_cast<double>(count);

  const Vec3 pi = position(e.i), pj = position(e.j);
  const Vec3 rij = sub(pj, pi);
  const double len = std::sqrt(dot(rij, rij));
  const Vec3 normal{rij[0] / len, rij[1] / len, rij[2] / len};
  // The circulator turns consistently around the edge, so the projected area
  // has one sign; heights are signed (a power cell may miss its generator).
  const double area = 0.5 * std::abs(dot(normal, area2));
  return {area * dot(normal, sub(centroid, pi)) / 3, area * dot(normal, sub(pj, centroid)) / 3};
}

// How far beyond the box the ghosts must reach so that every point of the
// ideal set inside the circumsphere of cell c is a site. For walls the ideal
// set ends one slab height beyond each wall, so lz is always enough in z.
double margin_needed(Triangulation::Cell_handle c, const Box& box, ZBoundary zb) {
  const Vec3& o = c->info();
  double radius = 0;
  for (int m = 0; m < 4; ++m) {
    const Vec3 d = sub(position(c->vertex(m)), o);
    radius = std::max(radius, std::sqrt(dot(d, d)));
  }
  double z = std::max(radius - (o[2] - box.zlo), o[2] + radius - box.zhi);
  if (zb == ZBoundary::walls) z = std::min(z, box.lz());
  return std::max(
      {radius - o[0], o[0] + radius - box.lx, radius - o[1], o[1] + radius - box.ly, z});
}

struct Tessellation {
  std::vector<double> volume;  // per real particle; empty unless exact
  // The smallest margin that this tessellation proves sufficient; infinite
  // when a real cell is unbounded.
  double needed_margin = 0;
};

Tessellation tessellate(const Positions& r, const Box& box, ZBoundary zb, double margin,
                        const std::string& where) {
  constexpr double kUnbounded = std::numeric_limits<double>::infinity();
  const std::size_t n = r.x.size();
  const auto points = sites(r, box, zb, margin);
  // The range constructor sorts the sites along a space-filling curve first.
  const Triangulation t(points.begin(), points.end());
  if (t.number_of_vertices() != points.size())
    fail(where, "two particles (or a particle and a periodic image) coincide");
  if (t.dimension() < 3) return {{}, kUnbounded};

  const auto real = [n](Triangulation::Vertex_handle v) { return v->info() < n; };
  std::vector<Triangulation::Vertex_handle> hull;
  t.adjacent_vertices(t.infinite_vertex(), std::back_inserter(hull));
  if (std::any_of(hull.begin(), hull.end(), real)) return {{}, kUnbounded};

  // A real cell is exact when the circumspheres of all Delaunay cells around
  // its particle (the balls in which a further site would cut it) hold no
  // missing point of the ideal set.
  std::vector<Triangulation::Cell_handle> cells;
  for (const auto c : t.finite_cell_handles())
    if (real(c->vertex(0)) || real(c->vertex(1)) || real(c->vertex(2)) || real(c->vertex(3)))
      cells.push_back(c);
  std::vector<double> need(cells.size());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < cells.size(); ++k) {
    cells[k]->info() = dual_vertex(cells[k]);
    need[k] = margin_needed(cells[k], box, zb);
  }
  Tessellation out;
  out.needed_margin = *std::max_element(need.begin(), need.end());
  if (out.needed_margin > margin) return out;

  // Each edge once, from its lower real end, in site order.
  std::vector<Triangulation::Vertex_handle> particle(n);
  for (const auto v : t.finite_vertex_handles())
    if (real(v)) particle[v->info()] = v;
  std::vector<SiteEdge> edges;
  std::vector<Triangulation::Edge> around;
  for (std::size_t i = 0; i < n; ++i) {
    around.clear();
    t.finite_incident_edges(particle[i], std::back_inserter(around));
    const std::size_t first = edges.size();
    for (const auto& e : around) {
      auto j = e.first->vertex(e.second);
      if (j == particle[i]) j = e.first->vertex(e.third);
      if (j->info() > i) edges.push_back({particle[i], j, e.first});
    }
    std::sort(edges.begin() + static_cast<std::ptrdiff_t>(first), edges.end(),
              [](const SiteEdge& a, const SiteEdge& b) { return a.j->info() < b.j->info(); });
  }
  std::vector<std::pair<double, double>> pyramid(edges.size());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < edges.size(); ++k) pyramid[k] = pyramids(t, edges[k]);

  // Summed serially in edge order: the volumes depend neither on the threads
  // nor on the run.
  out.volume.assign(n, 0);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    out.volume[edges[k].i->info()] += pyramid[k].first;
    if (real(edges[k].j)) out.volume[edges[k].j->info()] += pyramid[k].second;
  }
  return out;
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

  const double max_margin = z_ == ZBoundary::periodic ? std::min({box.lx, box.ly, box.lz()})
                                                      : std::min(box.lx, box.ly);
  double margin = start_margin_ > 0 ? start_margin_
                                    : 3 * std::cbrt(box.volume() / static_cast<double>(n));
  margin = std::min(margin, max_margin);
  for (;;) {
    Tessellation tess = tessellate(r, box, z_, margin, where);
    if (tess.needed_margin <= margin) {
      volume_ = std::move(tess.volume);
      break;
    }
    if (margin >= max_margin) {
      std::ostringstream what;
      what << std::setprecision(3)
           << "Voronoi cells would need ghost images more than one box edge ("
           << max_margin / frame.diameter << " d) beyond the box: too few particles";
      fail(where, what.str());
    }
    // The needed margin measured here suffices (10 % more absorbs rounding of
    // the cell vertices), but cells cut off only by a thin ghost layer
    // overestimate it grossly, hence at most a doubling per pass.
    margin = std::min({max_margin, 2 * margin, 1.1 * tess.needed_margin});
  }
  margin_ = margin;

  const double sphere = std::numbers::pi / 6 * std::pow(frame.diameter, 3);
  phi_loc_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    phi_loc_[i] = sphere / volume_[i];
    total_volume_ += volume_[i];
  }
}

}  // namespace granvdw
