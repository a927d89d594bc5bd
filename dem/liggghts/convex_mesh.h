#pragma once

// Triangle meshes of the cutter's walls for LIGGGHTS (`fix mesh/surface`), built from the
// corner points the Bullet stage's CutterModel gives (dem/cutter.h): the one description of
// the geometry. Every lip is a convex solid (its corner points are the vertices of its
// hull), so its surface is the convex hull of its points; each face is triangulated as a fan
// with outward normals (LIGGGHTS takes the side of a contact from the normal).

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace sampleline::dem::liggghts {

using Point3 = std::array<double, 3>;

struct Triangle {
  std::array<Point3, 3> v;  // counter-clockwise seen from outside
  Point3 normal;            // unit, outward
};

/// Surface of the convex hull of `points` (at least 4, not coplanar; duplicates allowed).
/// @throws std::invalid_argument for fewer than four points or a flat set.
std::vector<Triangle> ConvexHullSurface(const std::vector<Point3>& points);

/// Total area (m2) and the enclosed volume (m3, divergence theorem) of a closed surface.
double SurfaceArea(const std::vector<Triangle>& surface);
double EnclosedVolume(const std::vector<Triangle>& surface);

/// ASCII STL (`solid name ... endsolid`), metres, 9 significant digits.
/// @throws std::runtime_error if the file cannot be written.
void WriteAsciiStl(const std::vector<Triangle>& surface, const std::string& name,
                   const std::filesystem::path& file);

}  // namespace sampleline::dem::liggghts
