#pragma once

// One sphere on a sampler plate in LIGGGHTS with the pass's contact model
// (contact_mapping.h): the adhesion and incline tests' scene.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "dem/dem_config.h"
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

/// The script up to `fix integrate`: box, the table's properties, its contact model and
/// settings (contact_mapping.h) on particles and on the plate, time step; gravity along
/// `gravity` (three numbers or equal-style variables, v_name).
inline std::string PlatePreamble(const liggghts::PairTable& table, double dt_s,
                                 const std::string& gravity = "0 0 -1") {
  char step[64];
  std::snprintf(step, sizeof step, "timestep %.12g\n", dt_s);
  char skin[64];
  std::snprintf(skin, sizeof skin, "neighbor %.9g bin\n", liggghts::NeighborSkin(table));
  return std::string(
             "atom_style granular\natom_modify map array sort 0 0\nboundary f f f\nnewton off\n"
             "communicate single vel yes\nunits si\nhard_particles yes\n"
             "region domain block -0.05 0.05 -0.05 0.05 -0.05 0.1 units box\ncreate_box ") +
         std::to_string(table.types) + " domain\n" + skin + "neigh_modify delay 0\n" +
         liggghts::PropertyCommands(table) + liggghts::PairStyleCommand(table) + step +
         "fix pid all property/atom pid scalar no no no 0\n" +
         "fix gravity all gravity 9.81 vector " + gravity + "\n" +
         "fix plate all mesh/surface file plate.stl type " + std::to_string(liggghts::kWallType) +
         "\n" + liggghts::WallGranCommand(table, "walls", "mesh n_meshes 1 meshes plate") +
         "fix integrate all nve/sphere\nrun 0\n";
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

/// The single-particle scenes (issue 31 item 2, docs/dem.md "LIGGGHTS: the contact model"),
/// as a tilting table: a sphere set down at rest on a flat plate (the table's wall: the
/// sampler's steel or the belt), or on top of a fixed sphere of its own size (held by
/// `fix freeze`: the particle bed, as in the Bullet lab, dem/lab/incline.h), settles under
/// vertical gravity; then gravity turns towards +x to the tilt, evenly over `ramp_s`, and is
/// held there. Setting it down on the tilted support instead loads it at once: the rolling
/// spring overshoots, and on the sphere, where rolling steepens the tilt, that let it go
/// 1.3 deg below the closed form (measured, docs/dem.md).
enum class Support { kPlate, kSphere };

struct SphereEnd {
  bool in_box = false;  // false: it left the box (it fell off)
  liggghts::Point3 x{};
  liggghts::Point3 v{};
  double travel_m = 0.0;  // from where it was set down (1 m when it left the box)
};

/// Holds a sphere of class `class_index` (diameters_m[class_index]) at `tilt_rad` for
/// `hold_s` after the ramp.
inline SphereEnd HoldSphere(const liggghts::PairTable& table,
                            const std::vector<double>& diameters_m, int class_index,
                            double density_kg_per_m3, Support support, double tilt_rad,
                            double hold_s, const std::string& name, double ramp_s = 0.1) {
  const auto dir = PlateDir("hold_" + name);
  WritePlate(dir, 0.0);
  const double d = diameters_m.at(static_cast<std::size_t>(class_index));
  const double dt = liggghts::DefaultTimeStep(DemConfig{}, diameters_m, density_kg_per_m3);
  // On the plate: touching it at the origin. On the sphere: the fixed one three diameters
  // above the plate, so that one which rolls off falls more than a diameter before it lands.
  const double base_z = support == Support::kPlate ? 0.0 : 3.0 * d;
  const liggghts::Point3 x0{0.0, 0.0, base_z + (support == Support::kPlate ? 0.5 * d : d)};
  const int type = liggghts::ClassType(class_index);
  char buf[768];
  std::string script =
      "variable tilt equal 0\nvariable gx equal sin(v_tilt)\nvariable gz equal -cos(v_tilt)\n" +
      PlatePreamble(table, dt, "v_gx 0 v_gz");
  std::snprintf(buf, sizeof buf, "create_atoms %d single %.12g %.12g %.12g units box\n", type,
                x0[0], x0[1], x0[2]);
  script += buf;
  if (support == Support::kSphere) {
    std::snprintf(buf, sizeof buf, "create_atoms %d single 0 0 %.12g units box\n", type, base_z);
    script += buf;
  }
  std::snprintf(buf, sizeof buf, "set atom * diameter %.12g density %.12g\n", d, density_kg_per_m3);
  script += buf;
  script += "set atom 1 property/atom pid 1\n";
  if (support == Support::kSphere) {
    script += "set atom 2 property/atom pid 2\ngroup fixed id 2\nfix hold fixed freeze\n";
  }
  // Settle 20 ms; turn gravity (LAMMPS' ramp() runs over one run command); hold it in chunks
  // of 10 ms, ended once the sphere has gone a diameter (it moved: the hold has decided),
  // long before it could reach the plate's edges.
  const long chunk = std::max(1L, std::lround(0.01 / dt));
  const long chunks = std::max(1L, std::lround(hold_s / (static_cast<double>(chunk) * dt)));
  std::snprintf(buf, sizeof buf,
                "thermo_modify lost ignore\nrun %ld\nvariable tilt equal ramp(0,%.12g)\nrun %ld\n"
                "variable tilt equal %.12g\nvariable travel equal "
                "sqrt((x[1]-(%.12g))^2+y[1]^2+(z[1]-(%.12g))^2)\nvariable chunk loop %ld\n"
                "label hold\nrun %ld\nif \"${travel} > %.12g\" then \"jump SELF held\"\n"
                "next chunk\njump SELF hold\nlabel held\n",
                std::lround(0.02 / dt), tilt_rad, std::max(1L, std::lround(ramp_s / dt)), tilt_rad,
                x0[0], x0[2], chunks, chunk, d);
  script += buf;
  {
    std::ofstream in(dir / "plate.in");
    in << script
       << "write_dump all custom end.dump f_pid type x y z vx vy vz modify format \"%.0f %d "
          "%.10g %.10g %.10g %.10g %.10g %.10g\"\n";
  }
  liggghts::LiggghtsConfig lc;
  lc.max_wall_s = 600.0;
  liggghts::RunLiggghts(lc, dir / "plate.in", dir, "single-particle test " + name);
  SphereEnd out;
  out.travel_m = 1.0;
  liggghts::ReadDump(dir / "end.dump", {2, 2, table.types}, [&](const liggghts::DumpFrame& f) {
    for (const auto& a : f.atoms) {
      if (a.pid != 1) continue;
      out.in_box = true;
      out.x = {a.x[0], a.x[1], a.x[2]};
      out.v = {a.v[0], a.v[1], a.v[2]};
      out.travel_m = std::hypot(a.x[0] - x0[0], a.x[1] - x0[1], a.x[2] - x0[2]);
    }
  });
  std::filesystem::remove_all(dir);
  return out;
}

struct DropResult {
  double impact_speed_m_per_s = 0.0;   // the fastest downward speed before the contact
  double top_speed_m_per_s = 0.0;      // the fastest upward speed in the contact
  double rebound_speed_m_per_s = 0.0;  // upward, as the contact ends (the gap back to 0)
  double restitution = 0.0;            // rebound / impact
};

/// Drops a sphere of class `class_index` from rest with its lowest point `height_m` above a
/// flat plate (the table's wall) and reads its height and vertical speed every step; at
/// `time_step_s` (0: the default step). The rebound is the speed as the sphere leaves the
/// plate (interpolated to the gap's return to 0): LIGGGHTS' Hertz dashpot may pull at the end
/// of the contact, so its top speed comes earlier and is higher. (The Bullet lab's RunDropTest
/// reads the top speed, dem/lab/calibration.h: a Bullet contact cannot pull, and the two are
/// the same there.)
inline DropResult DropSphere(const liggghts::PairTable& table,
                             const std::vector<double>& diameters_m, int class_index,
                             double density_kg_per_m3, double height_m, const std::string& name,
                             double time_step_s = 0.0) {
  const auto dir = PlateDir("drop_" + name);
  WritePlate(dir, 0.0);
  const double d = diameters_m.at(static_cast<std::size_t>(class_index));
  const double dt = time_step_s > 0.0
                        ? time_step_s
                        : liggghts::DefaultTimeStep(DemConfig{}, diameters_m, density_kg_per_m3);
  // Free fall sqrt(2 h / g), then the rebound's rise (at most 0.3 x the impact speed) and back.
  const double fall_s = std::sqrt(2.0 * height_m / kGravityMPerS2);
  const long steps = std::lround(1.7 * fall_s / dt);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "create_atoms %d single 0 0 %.12g units box\nset atom * diameter %.12g density "
                "%.12g property/atom pid 1\nthermo_modify lost ignore\ndump drop all custom 1 "
                "drop.dump f_pid type x y z vx vy vz\ndump_modify drop format \"%%.0f %%d %%.10g "
                "%%.10g %%.10g %%.10g %%.10g %%.10g\"\nrun %ld\n",
                liggghts::ClassType(class_index), 0.5 * d + height_m, d, density_kg_per_m3, steps);
  {
    std::ofstream in(dir / "plate.in");
    in << PlatePreamble(table, dt) << buf;
  }
  liggghts::LiggghtsConfig lc;
  lc.max_wall_s = 600.0;
  liggghts::RunLiggghts(lc, dir / "plate.in", dir, "drop test " + name);
  DropResult out;
  bool rebounding = false, done = false;
  double last_gap = 0.0, last_vz = 0.0;
  liggghts::ReadDump(dir / "drop.dump", {1, 1, table.types}, [&](const liggghts::DumpFrame& f) {
    if (done || f.atoms.empty()) return;
    const double vz = f.atoms.front().v[2];
    const double gap = f.atoms.front().x[2] - 0.5 * d;  // the plate's top is z = 0
    if (!rebounding) {
      out.impact_speed_m_per_s = std::max(out.impact_speed_m_per_s, -vz);
      if (vz > 0.0) rebounding = true;
    }
    if (rebounding) {
      out.top_speed_m_per_s = std::max(out.top_speed_m_per_s, vz);
      if (gap >= 0.0 && last_gap < 0.0) {
        const double w = -last_gap / (gap - last_gap);
        out.rebound_speed_m_per_s = last_vz + w * (vz - last_vz);
        done = true;
      }
    }
    last_gap = gap;
    last_vz = vz;
  });
  out.restitution =
      out.impact_speed_m_per_s > 0.0 ? out.rebound_speed_m_per_s / out.impact_speed_m_per_s : 0.0;
  std::filesystem::remove_all(dir);
  return out;
}

struct RestAngle {
  double rest_rad = 0.0;      // steepest tilt at which the sphere stayed
  double moves_at_rad = 0.0;  // shallowest at which it moved (pi / 2: it stayed at every tilt)
  int tilts = 0;
};

/// The steepest tilt at which the sphere stays, by bisection over [0, 90] deg down to
/// `resolution_rad`, with the Bullet lab's rule (incline.h): it moved if at the end of the
/// hold it is faster than 1 cm/s or has gone a diameter (sliding or rolling 0.25 deg above
/// the critical tilt accelerates at about 0.05 m/s^2: 6 mm and 2.5 cm/s in 0.5 s).
inline RestAngle BisectRestAngle(const liggghts::PairTable& table,
                                 const std::vector<double>& diameters_m, int class_index,
                                 double density_kg_per_m3, Support support, const std::string& name,
                                 double hold_s = 0.5,
                                 double resolution_rad = 0.25 * 3.14159265358979323846 / 180.0) {
  const double d = diameters_m.at(static_cast<std::size_t>(class_index));
  const auto moves = [&](double tilt) {
    const SphereEnd e =
        HoldSphere(table, diameters_m, class_index, density_kg_per_m3, support, tilt, hold_s, name);
    return !e.in_box || e.travel_m > d || std::hypot(e.v[0], e.v[1], e.v[2]) > 0.01;
  };
  RestAngle out;
  double stays = 0.0, moved = 0.5 * 3.14159265358979323846;
  out.tilts = 1;
  if (!moves(moved)) {
    out.rest_rad = out.moves_at_rad = moved;
    return out;
  }
  while (moved - stays > resolution_rad) {
    const double mid = 0.5 * (stays + moved);
    (moves(mid) ? moved : stays) = mid;
    ++out.tilts;
  }
  out.rest_rad = stays;
  out.moves_at_rad = moved;
  return out;
}

}  // namespace sampleline::dem::testing
