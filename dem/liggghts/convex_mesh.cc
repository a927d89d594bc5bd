#include "dem/liggghts/convex_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace sampleline::dem::liggghts {
namespace {

Point3 Sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double Dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point3 Cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double Norm(const Point3& a) { return std::sqrt(Dot(a, a)); }

struct Plane {
  Point3 n;                   // unit, outward
  std::vector<bool> members;  // which points lie on it
};

// The points apart from any within `tol` of an earlier one.
std::vector<Point3> DistinctPoints(const std::vector<Point3>& input, double tol) {
  std::vector<Point3> pts;
  for (const auto& p : input) {
    const bool seen = std::any_of(pts.begin(), pts.end(),
                                  [&](const Point3& q) { return Norm(Sub(p, q)) <= tol; });
    if (!seen) pts.push_back(p);
  }
  return pts;
}

// A face of the hull is a plane through three points with every point on its inner side
// (the lips have a dozen corners, so trying every triple is cheap and exact).
std::vector<Plane> HullPlanes(const std::vector<Point3>& pts, double scale, double tol) {
  std::vector<Plane> planes;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        Point3 normal = Cross(Sub(pts[j], pts[i]), Sub(pts[k], pts[i]));
        const double len = Norm(normal);
        if (len <= 1e-12 * std::max(scale * scale, 1e-6)) continue;  // collinear
        for (double& c : normal) c /= len;
        double above = 0.0, below = 0.0;
        for (const auto& p : pts) {
          const double s = Dot(normal, Sub(p, pts[i]));
          above = std::max(above, s);
          below = std::min(below, s);
        }
        if (above > tol && below < -tol) continue;  // points on both sides: not a face
        if (above > tol) {
          for (double& c : normal) c = -c;
        }
        // One face, however many triples span it: a face is the set of points on it.
        std::vector<bool> members(n);
        for (std::size_t m = 0; m < n; ++m) {
          members[m] = std::fabs(Dot(normal, Sub(pts[m], pts[i]))) <= tol;
        }
        const bool known = std::any_of(planes.begin(), planes.end(),
                                       [&](const Plane& q) { return q.members == members; });
        if (!known) planes.push_back({normal, std::move(members)});
      }
    }
  }
  return planes;
}

// The triangles of one face, fanned from the corners of its points' 2-D hull, into `out`.
void TriangulateFace(const Plane& pl, const std::vector<Point3>& pts, double tol,
                     std::vector<Triangle>& out) {
  const std::size_t n = pts.size();
  std::vector<Point3> face;
  for (std::size_t m = 0; m < n; ++m) {
    if (pl.members[m]) face.push_back(pts[m]);
  }
  if (face.size() < 3) return;  // cannot happen for a plane through three hull points
  Point3 c{0.0, 0.0, 0.0};
  for (const auto& p : face) {
    for (int a = 0; a < 3; ++a) c[a] += p[a] / static_cast<double>(face.size());
  }
  // In-plane axes (u, w = n x u): the face's corners are the 2-D convex hull of its
  // points (Andrew's monotone chain, counter-clockwise about the outward normal), so a
  // point inside a face or on an edge makes no sliver triangle.
  Point3 u = Sub(face.front(), c);
  const double lu = Norm(u);
  for (double& x : u) x /= lu;
  const Point3 w = Cross(pl.n, u);
  struct P2 {
    double a, b;
    Point3 p;
  };
  std::vector<P2> flat;
  for (const auto& p : face) flat.push_back({Dot(Sub(p, c), u), Dot(Sub(p, c), w), p});
  std::sort(flat.begin(), flat.end(),
            [](const P2& x, const P2& y) { return x.a < y.a || (x.a == y.a && x.b < y.b); });
  auto turn = [](const P2& o, const P2& x, const P2& y) {
    return (x.a - o.a) * (y.b - o.b) - (x.b - o.b) * (y.a - o.a);
  };
  std::vector<P2> hull(2 * flat.size());
  std::size_t m = 0;
  for (std::size_t i = 0; i < flat.size(); ++i) {
    while (m >= 2 && turn(hull[m - 2], hull[m - 1], flat[i]) <= tol * lu) --m;
    hull[m++] = flat[i];
  }
  for (std::size_t i = flat.size() - 1, lower = m + 1; i-- > 0;) {
    while (m >= lower && turn(hull[m - 2], hull[m - 1], flat[i]) <= tol * lu) --m;
    hull[m++] = flat[i];
  }
  hull.resize(m - 1);  // the last point is the first again
  for (std::size_t k = 1; k + 1 < hull.size(); ++k) {
    out.push_back({{hull[0].p, hull[k].p, hull[k + 1].p}, pl.n});
  }
}

}  // namespace

std::vector<Triangle> ConvexHullSurface(const std::vector<Point3>& input) {
  // Distinct points only: the lips' corner lists repeat none, but a degenerate bevel could.
  double scale = 0.0;
  for (const auto& p : input)
    scale = std::max({scale, std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])});
  // Corners come in float (btScalar) and rotated: points of one face are coplanar only to
  // ~1e-7 of the coordinates; 1e-6 of them is far below any feature of a lip (mm).
  const double tol = 1e-6 * std::max(scale, 1e-3);
  const std::vector<Point3> pts = DistinctPoints(input, tol);
  if (pts.size() < 4) {
    throw std::invalid_argument("convex mesh: needs at least 4 distinct points, got " +
                                std::to_string(pts.size()));
  }
  const std::vector<Plane> planes = HullPlanes(pts, scale, tol);
  if (planes.size() < 4) throw std::invalid_argument("convex mesh: the points are coplanar");
  std::vector<Triangle> out;
  for (const Plane& pl : planes) TriangulateFace(pl, pts, tol, out);
  return out;
}

double SurfaceArea(const std::vector<Triangle>& surface) {
  double a = 0.0;
  for (const auto& t : surface) a += 0.5 * Norm(Cross(Sub(t.v[1], t.v[0]), Sub(t.v[2], t.v[0])));
  return a;
}

double EnclosedVolume(const std::vector<Triangle>& surface) {
  double v = 0.0;
  for (const auto& t : surface) v += Dot(t.v[0], Cross(t.v[1], t.v[2])) / 6.0;
  return v;
}

void WriteAsciiStl(const std::vector<Triangle>& surface, const std::string& name,
                   const std::filesystem::path& file) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "w"),
                                                          &std::fclose);
  if (!f) throw std::runtime_error("cannot write mesh " + file.string());
  std::fprintf(f.get(), "solid %s\n", name.c_str());
  for (const auto& t : surface) {
    std::fprintf(f.get(), "facet normal %.9g %.9g %.9g\nouter loop\n", t.normal[0], t.normal[1],
                 t.normal[2]);
    for (const auto& p : t.v) std::fprintf(f.get(), "vertex %.9g %.9g %.9g\n", p[0], p[1], p[2]);
    std::fprintf(f.get(), "endloop\nendfacet\n");
  }
  std::fprintf(f.get(), "endsolid %s\n", name.c_str());
  if (std::ferror(f.get())) throw std::runtime_error("cannot write mesh " + file.string());
}

}  // namespace sampleline::dem::liggghts
