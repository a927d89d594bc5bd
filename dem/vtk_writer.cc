#include "dem/vtk_writer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

namespace sampleline::dem {
namespace {

// Faces of a convex hull: for each face plane, its corner points ordered around the face.
// The wall's planes sit a contact margin inside the corners (particle_world.cc), so a
// corner lies on a face when its distance along the normal is the largest of all corners,
// not when it is 0: matching 0 found no corner on any plane, and every frame had
// "POLYGONS 0 0" (issue 15).
std::vector<std::vector<btVector3>> HullFaces(const Wall& wall) {
  std::vector<std::vector<btVector3>> faces;
  for (const auto& pl : wall.planes) {
    const btVector3 n(pl.x(), pl.y(), pl.z());
    btScalar outermost = -std::numeric_limits<btScalar>::infinity();
    for (const auto& p : wall.local_points) outermost = std::max(outermost, n.dot(p));
    std::vector<btVector3> pts;
    for (const auto& p : wall.local_points) {
      // 1e-6 m: far below any cutter dimension, far above float round-off at 1 m.
      if (outermost - n.dot(p) < 1e-6f) {
        bool dup = false;
        for (const auto& q : pts) dup = dup || (q - p).length2() < 1e-14f;
        if (!dup) pts.push_back(p);
      }
    }
    if (pts.size() < 3) continue;
    btVector3 c(0, 0, 0);
    for (const auto& p : pts) c += p;
    c /= static_cast<btScalar>(pts.size());
    const btVector3 e1 = (pts[0] - c).normalized();
    const btVector3 e2 = n.cross(e1);
    std::sort(pts.begin(), pts.end(), [&](const btVector3& a, const btVector3& b) {
      return std::atan2((a - c).dot(e2), (a - c).dot(e1)) <
             std::atan2((b - c).dot(e2), (b - c).dot(e1));
    });
    faces.push_back(pts);
  }
  return faces;
}

}  // namespace

void WriteVtkFrame(const ParticleWorld& world, const std::string& path, double time_s) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("VTK output: cannot write " + path);
  std::vector<btVector3> points;
  std::vector<double> radius;
  std::vector<int> cls;
  for (int slot : world.active()) {
    const Particle& p = world.particle(slot);
    points.push_back(world.Position(slot));
    radius.push_back(p.radius_m);
    cls.push_back(p.class_index);
  }
  const std::size_t n_particles = points.size();
  std::vector<std::vector<std::size_t>> polygons;
  for (int w = 0; w < world.wall_count(); ++w) {
    const Wall& wall = world.wall(w);
    const btTransform pose = world.WallPose(w);
    for (const auto& face : HullFaces(wall)) {
      std::vector<std::size_t> poly;
      for (const auto& p : face) {
        poly.push_back(points.size());
        points.push_back(pose(p));
        radius.push_back(0.0);
        cls.push_back(-1);
      }
      polygons.push_back(poly);
    }
  }
  out << "# vtk DataFile Version 3.0\nsampleline dem frame t=" << time_s << " s\nASCII\n"
      << "DATASET POLYDATA\nPOINTS " << points.size() << " float\n";
  for (const auto& p : points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "VERTICES " << n_particles << ' ' << 2 * n_particles << '\n';
  for (std::size_t i = 0; i < n_particles; ++i) out << "1 " << i << '\n';
  std::size_t poly_size = 0;
  for (const auto& poly : polygons) poly_size += poly.size() + 1;
  out << "POLYGONS " << polygons.size() << ' ' << poly_size << '\n';
  for (const auto& poly : polygons) {
    out << poly.size();
    for (std::size_t i : poly) out << ' ' << i;
    out << '\n';
  }
  out << "POINT_DATA " << points.size() << "\nSCALARS radius float 1\nLOOKUP_TABLE default\n";
  for (double r : radius) out << r << '\n';
  out << "SCALARS class int 1\nLOOKUP_TABLE default\n";
  for (int c : cls) out << c << '\n';
  if (!out) throw std::runtime_error("VTK output: write failed for " + path);
}

}  // namespace sampleline::dem
