#include "dem/liggghts/pass_script.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "plant_models/config.h"

namespace sampleline::dem::liggghts {
namespace {

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

void Validate(const PassScript& s) {
  if (!(s.time_step_s > 0.0) || s.steps_per_slice < 1 || s.rest_slices < 1 || s.first_settle < 0 ||
      s.first_settle > static_cast<int>(s.slices.size()) || !(s.density_kg_per_m3 > 0.0) ||
      s.table.types < 2 || s.mesh_files.empty()) {
    throw std::invalid_argument("liggghts pass script: inconsistent description");
  }
  for (int d = 0; d < 3; ++d) {
    if (!(s.box[2 * d + 1] > s.box[2 * d]))
      throw std::invalid_argument("liggghts pass script: empty box");
  }
}

}  // namespace

std::string PassScriptText(const PassScript& s) {
  Validate(s);
  const int wall_type = kWallType;
  std::string o;
  o += "# One cutter pass, written by sampleline (dem/liggghts/pass_script.h).\n";
  o += "atom_style granular\natom_modify map array sort 0 0\n";
  // Fixed walls of the box: what leaves it is lost (thermo_modify lost ignore) and counted
  // as reject, as the Bullet stage does with particles far from the cutter.
  o += "boundary f f f\nnewton off\ncommunicate single vel yes\nunits si\n";
  o += "hard_particles yes\n";  // the boundaries' 1e11 Pa is above LIGGGHTS' default cap
  o += "region domain block " + Num(s.box[0]) + " " + Num(s.box[1]) + " " + Num(s.box[2]) + " " +
       Num(s.box[3]) + " " + Num(s.box[4]) + " " + Num(s.box[5]) + " units box\n";
  o += "create_box " + std::to_string(s.table.types) + " domain\n";
  o += "neighbor " + Num(NeighborSkin(s.table)) + " bin\nneigh_modify delay 0\n";
  o += PropertyCommands(s.table);
  o += PairStyleCommand(s.table);
  o += "timestep " + Num(s.time_step_s) + "\n";
  o += "fix pid all property/atom pid scalar no no no 0\n";
  o += "fix gravity all gravity " + Num(plant::kGravityMPerS2) + " vector 0 0 -1\n";
  std::string meshes;
  for (std::size_t i = 0; i < s.mesh_files.size(); ++i) {
    const std::string id = "wall" + std::to_string(i);
    o += "fix " + id + " all mesh/surface file " + s.mesh_files[i] + " type " +
         std::to_string(wall_type) + "\n";
    meshes += " " + id;
  }
  o += WallGranCommand(s.table, "walls",
                       "mesh n_meshes " + std::to_string(s.mesh_files.size()) + " meshes" + meshes);
  const double rate0 = s.slices.empty() ? 0.0 : s.slices.front().cutter_rate;
  o += "variable w equal " + Num(rate0) + "\nvariable zero equal 0\n";
  for (std::size_t i = 0; i < s.mesh_files.size(); ++i) {
    const std::string id = "wall" + std::to_string(i);
    if (s.rotary) {
      o += "fix move" + std::to_string(i) + " all move/mesh mesh " + id +
           " rotate/variable origin 0 0 0 axis 0 0 1 omega v_w\n";
    } else {
      o += "fix move" + std::to_string(i) + " all move/mesh mesh " + id +
           " linear/variable v_w v_zero v_zero\n";
    }
  }
  o += "fix integrate all nve/sphere\n";
  // Speed relative to the cutter of the particles still in or on it.
  const std::string rel = s.rotary ? "(vx+v_w*y)^2+(vy-v_w*x)^2+vz^2" : "(vx-v_w)^2+vy^2+vz^2";
  o += "variable fast atom \"(z > " + Num(s.rest_floor_z_m) + ")*((" + rel + ") > " +
       Num(s.rest_speed_m_per_s * s.rest_speed_m_per_s) + ")\"\n";
  o += "compute nfast all reduce sum v_fast\nvariable nfast equal c_nfast\n";
  // Thermo on the last step of every run keeps c_nfast current for the checks below.
  o +=
      "thermo_style custom step atoms c_nfast\nthermo 1000000\nthermo_modify lost ignore norm no\n";
  o += "run 0\n";  // property/atom needs a run before `set` may write it
  o += "dump frames all custom " + std::to_string(s.steps_per_slice) + " " + s.dump_file +
       " f_pid type x y z vx vy vz\n";
  o += "dump_modify frames format \"%.0f %d %.10g %.10g %.10g %.10g %.10g %.10g\"\n";
  o += "variable lastfast equal -1\n";
  for (std::size_t k = 0; k < s.slices.size(); ++k) {
    const ScriptSlice& sl = s.slices[k];
    o += "variable w equal " + Num(sl.cutter_rate) + "\n";
    for (const ScriptParticle& p : sl.enter) {
      const std::string at = Num(p.x[0]) + " " + Num(p.x[1]) + " " + Num(p.x[2]);
      o += "create_atoms " + std::to_string(p.type) + " single " + at + " units box\n";
      // The new atom is the only one at its point (entry positions never overlap), so a
      // tiny region selects it without knowing the tag LIGGGHTS gave it.
      o += "region new sphere " + at + " 1e-7 units box\n";
      o += "set region new diameter " + Num(p.diameter_m) + " density " + Num(s.density_kg_per_m3) +
           " vx " + Num(p.v[0]) + " vy " + Num(p.v[1]) + " vz " + Num(p.v[2]) +
           " property/atom pid " + std::to_string(p.pid) + "\n";
      o += "region new delete\n";
    }
    o += "run " + std::to_string(s.steps_per_slice) + "\n";
    o += "if \"${nfast} > 0\" then \"variable lastfast equal " + std::to_string(k) + "\"\n";
    const int k_int = static_cast<int>(k);
    if (k_int + 1 >= s.first_settle && k_int - s.rest_slices >= -1) {
      o += "if \"${lastfast} <= " + std::to_string(k_int - s.rest_slices) +
           "\" then \"jump SELF settled\"\n";
    }
  }
  o += "label settled\nprint \"" + std::string(kEndMarker) + "\" file " + s.end_file + "\n";
  return o;
}

}  // namespace sampleline::dem::liggghts
