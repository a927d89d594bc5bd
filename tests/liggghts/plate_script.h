#pragma once

// One sphere on a sampler plate in LIGGGHTS with the pass's contact model
// (contact_mapping.h): the adhesion and incline tests' scene.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "dem/liggghts/contact_mapping.h"
#include "dem/liggghts/convex_mesh.h"
#include "dem/liggghts/dump_reader.h"
#include "dem/liggghts/launcher.h"
#include "tests/liggghts/test_dir.h"

namespace sampleline::dem::testing {

/// A fresh folder for one LIGGGHTS run (test_dir.h).
inline std::filesystem::path PlateDir(const std::string& name) {
  return FreshTestDir("plate_" + name);
}

/// A 40 x 40 x 4 mm slab whose top face is the plane z = 0 turned by `tilt_rad` about the
/// y axis, written to dir/plate.stl.
inline void WritePlate(const std::filesystem::path& dir, double tilt_rad) {
  std::vector<liggghts::Point3> slab;
  const double c = std::cos(tilt_rad), s = std::sin(tilt_rad);
  for (double x : {-0.02, 0.02}) {
    for (double y : {-0.02, 0.02}) {
      for (double z : {-0.004, 0.0}) slab.push_back({c * x + s * z, y, -s * x + c * z});
    }
  }
  liggghts::WriteAsciiStl(liggghts::ConvexHullSurface(slab), "plate", dir / "plate.stl");
}

/// The script up to `fix integrate`: box, the table's properties, the contact model on
/// particles and on the plate (plus `extra`, e.g. " tangential_reduce on"), time step.
inline std::string PlatePreamble(const liggghts::PairTable& table, double dt_s,
                                 const std::string& extra) {
  char step[64];
  std::snprintf(step, sizeof step, "timestep %.12g\n", dt_s);
  return std::string(
             "atom_style granular\natom_modify map array sort 0 0\nboundary f f f\nnewton off\n"
             "communicate single vel yes\nunits si\nhard_particles yes\n"
             "region domain block -0.05 0.05 -0.05 0.05 -0.05 0.1 units box\ncreate_box 2 "
             "domain\nneighbor 0.001 bin\nneigh_modify delay 0\n") +
         liggghts::PropertyCommands(table) + "pair_style gran " + liggghts::kContactModel + extra +
         "\npair_coeff * *\n" + step + "fix pid all property/atom pid scalar no no no 0\n" +
         "fix gravity all gravity 9.81 vector 0 0 -1\n" +
         "fix plate all mesh/surface file plate.stl type " + std::to_string(liggghts::kWallType) +
         "\n" + "fix walls all wall/gran " + liggghts::kContactModel +
         " mesh n_meshes 1 meshes plate" + extra + "\nfix integrate all nve/sphere\nrun 0\n";
}

/// Runs `script` (PlatePreamble and what follows it) in `dir` as plate.in, writes the end
/// state and returns the centre of the one sphere (class 0), nullopt if it left the box.
inline std::optional<liggghts::Point3> RunPlate(const std::filesystem::path& dir,
                                                const std::string& script, double max_wall_s,
                                                const std::string& what) {
  {
    std::ofstream in(dir / "plate.in");
    in << script
       << "write_dump all custom end.dump f_pid type x y z vx vy vz modify format \"%.0f %d "
          "%.10g %.10g %.10g %.10g %.10g %.10g\"\n";
  }
  liggghts::LiggghtsConfig lc;
  lc.max_wall_s = max_wall_s;
  liggghts::RunLiggghts(lc, dir / "plate.in", dir, what);
  std::optional<liggghts::Point3> x;
  liggghts::ReadDump(
      dir / "end.dump", {1, 1, liggghts::ClassType(0)}, [&](const liggghts::DumpFrame& f) {
        if (!f.atoms.empty())
          x = liggghts::Point3{f.atoms.front().x[0], f.atoms.front().x[1], f.atoms.front().x[2]};
      });
  return x;
}

}  // namespace sampleline::dem::testing
