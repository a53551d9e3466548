#pragma once
// Reference Voronoi cell, independent of CGAL: a box clipped by the bisector
// half-space of every periodic image of every other particle (and by the wall
// planes), then its volume. Quadratic and slow; for a few cells of a test.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "frame.hpp"
#include "voronoi/voronoi.hpp"

namespace granvdw::test {

using Vec3 = std::array<double, 3>;

inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// A convex polyhedron as its faces, each an ordered loop of vertices.
class ConvexPolyhedron {
 public:
  static ConvexPolyhedron box(const Vec3& lo, const Vec3& hi) {
    const auto v = [&](int i, int j, int k) {
      return Vec3{i ? hi[0] : lo[0], j ? hi[1] : lo[1], k ? hi[2] : lo[2]};
    };
    ConvexPolyhedron p;
    p.scale_ = std::sqrt(dot(hi - lo, hi - lo));
    p.faces_ = {{v(0, 0, 0), v(0, 1, 0), v(0, 1, 1), v(0, 0, 1)},
                {v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1)},
                {v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1)},
                {v(0, 1, 0), v(1, 1, 0), v(1, 1, 1), v(0, 1, 1)},
                {v(0, 0, 0), v(1, 0, 0), v(1, 1, 0), v(0, 1, 0)},
                {v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)}};
    return p;
  }

  // Keeps the part where dot(normal, p - point) <= 0.
  void clip(const Vec3& normal, const Vec3& point) {
    const double tol = 1e-14 * scale_ * std::sqrt(dot(normal, normal));
    const auto side = [&](const Vec3& p) { return dot(normal, p - point); };
    bool cuts = false;
    for (const auto& f : faces_)
      for (const auto& p : f) cuts |= side(p) > tol;
    if (!cuts) return;

    std::vector<std::vector<Vec3>> kept;
    std::vector<Vec3> cap;
    for (const auto& f : faces_) {
      std::vector<Vec3> out;
      for (std::size_t k = 0; k < f.size(); ++k) {
        const Vec3& a = f[k];
        const Vec3& b = f[(k + 1) % f.size()];
        const double sa = side(a), sb = side(b);
        if (sa <= tol) out.push_back(a);
        if (std::abs(sa) <= tol) cap.push_back(a);
        if ((sa < -tol && sb > tol) || (sa > tol && sb < -tol)) {
          const double t = sa / (sa - sb);
          const Vec3 c{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
                       a[2] + t * (b[2] - a[2])};
          out.push_back(c);
          cap.push_back(c);
        }
      }
      if (out.size() >= 3) kept.push_back(std::move(out));
    }
    faces_ = std::move(kept);

    // The new face: the cut points, deduplicated, in angular order about
    // their centroid within the cutting plane.
    std::vector<Vec3> unique;
    for (const auto& c : cap) {
      const bool seen = std::any_of(unique.begin(), unique.end(), [&](const Vec3& u) {
        return std::sqrt(dot(u - c, u - c)) <= 1e-12 * scale_;
      });
      if (!seen) unique.push_back(c);
    }
    if (unique.size() < 3) return;
    Vec3 centre{0, 0, 0};
    for (const auto& u : unique)
      for (int k = 0; k < 3; ++k) centre[k] += u[k] / static_cast<double>(unique.size());
    const Vec3 e1 = unique[0] - centre;
    const Vec3 e2 = cross(normal, e1);
    std::sort(unique.begin(), unique.end(), [&](const Vec3& a, const Vec3& b) {
      return std::atan2(dot(a - centre, e2), dot(a - centre, e1)) <
             std::atan2(dot(b - centre, e2), dot(b - centre, e1));
    });
    faces_.push_back(std::move(unique));
  }

  // Sum of the pyramids from an interior point over the faces.
  double volume() const {
    Vec3 ref{0, 0, 0};
    std::size_t count = 0;
    for (const auto& f : faces_)
      for (const auto& p : f) {
        for (int k = 0; k < 3; ++k) ref[k] += p[k];
        ++count;
      }
    for (double& u : ref) u /= static_cast<double>(count);
    double v = 0;
    for (const auto& f : faces_) {
      Vec3 area2{0, 0, 0};
      for (std::size_t k = 1; k + 1 < f.size(); ++k) {
        const Vec3 w = cross(f[k] - f[0], f[k + 1] - f[0]);
        for (int m = 0; m < 3; ++m) area2[m] += w[m];
      }
      const double a2 = std::sqrt(dot(area2, area2));
      if (a2 == 0) continue;
      v += a2 / 2 * std::abs(dot(area2, f[0] - ref)) / a2 / 3;
    }
    return v;
  }

 private:
  double scale_ = 1;
  std::vector<std::vector<Vec3>> faces_;
};

// The Voronoi cell volume of particle i, from the bisectors with all images
// in the 3 x 3 (x 3 when periodic in z) neighbouring boxes; valid while the
// cell stays within half a box length of its particle.
inline double brute_force_cell_volume(const Frame& f, std::size_t i, ZBoundary zb) {
  const Box& b = f.box;
  const Vec3 pi{f.x[i], f.y[i], f.z[i]};
  const bool walls = zb == ZBoundary::walls;
  auto cell = ConvexPolyhedron::box({pi[0] - b.lx, pi[1] - b.ly, walls ? b.zlo : pi[2] - b.lz()},
                                    {pi[0] + b.lx, pi[1] + b.ly, walls ? b.zhi : pi[2] + b.lz()});
  std::vector<Vec3> others;
  for (std::size_t j = 0; j < f.size(); ++j)
    for (int a = -1; a <= 1; ++a)
      for (int c = -1; c <= 1; ++c)
        for (int e = walls ? 0 : -1; e <= (walls ? 0 : 1); ++e)
          if (j != i || a != 0 || c != 0 || e != 0)
            others.push_back({f.x[j] + a * b.lx, f.y[j] + c * b.ly, f.z[j] + e * b.lz()});
  // Nearest first, so that the cell shrinks early and later cuts are no-ops.
  std::sort(others.begin(), others.end(), [&](const Vec3& p, const Vec3& q) {
    return dot(p - pi, p - pi) < dot(q - pi, q - pi);
  });
  for (const auto& q : others)
    cell.clip(q - pi, {(q[0] + pi[0]) / 2, (q[1] + pi[1]) / 2, (q[2] + pi[2]) / 2});
  return cell.volume();
}

}  // namespace granvdw::test
