#include "dem/lab/liggghts_heap.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>
#include <vector>

#include "dem/lab/lab_tools.h"
#include "dem/lab/pour_inlet.h"
#include "dem/liggghts/dump_reader.h"
#include "dem/liggghts/launcher.h"
#include "dem/liggghts/pass_script.h"

namespace sampleline::dem {
namespace {

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

double ChildrenCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// A recent pour: where it entered (relative to the inlet plane) and when.
struct Recent {
  double x, y, radius, t;
};

// Up to the pours: the box, the table, the belt floor, and the variables the pours and the
// settling read (the resting top, the inlet's height, the fastest particle).
std::string HeapPreamble(const liggghts::PairTable& table, double dt, double d_max) {
  std::string s = "# A poured heap, written by sampleline (dem/lab/liggghts_heap.h).\n";
  s += "atom_style granular\natom_modify map array sort 0 0\nboundary f f f\nnewton off\n";
  s += "communicate single vel yes\nunits si\nhard_particles yes\n";
  // The Bullet lab's floor is 1 m across; the box is that, 0.4 m high.
  s += "region domain block -0.5 0.5 -0.5 0.5 -0.01 0.4 units box\n";
  s += "create_box " + std::to_string(table.types) + " domain\n";
  s += "neighbor " + Num(liggghts::NeighborSkin(table)) + " bin\nneigh_modify delay 0\n";
  s += liggghts::PropertyCommands(table);
  s += liggghts::PairStyleCommand(table);
  s += "timestep " + Num(dt) + "\n";
  s += "fix pid all property/atom pid scalar no no no 0\n";
  s += "fix gravity all gravity " + Num(kGravityMPerS2) + " vector 0 0 -1\n";
  s += liggghts::WallGranCommand(
      table, "floor", "primitive type " + std::to_string(liggghts::kWallType) + " zplane 0.0");
  s += "fix integrate all nve/sphere\n";
  // RestingTop's rule: the highest centre of a particle slower than 5 cm/s (0 if none).
  s += "variable slow atom \"(vx*vx+vy*vy+vz*vz) < 0.0025\"\nvariable zslow atom \"v_slow*z\"\n";
  s += "compute top all reduce max v_zslow\n";
  s += "variable speed atom \"sqrt(vx*vx+vy*vy+vz*vz)\"\ncompute vmax all reduce max v_speed\n";
  // The inlet never comes down: the highest of top + 3 top sizes so far (zlast, frozen after
  // each pour). The resting top can drop when the apex grain starts to move, and an inlet
  // that came down with it put a new particle into the one poured an interval before at the
  // higher plane (that heap's first run lost 103 of 2000 particles, blown out of the box at up
  // to 5.8 m/s); the recent pours' check assumes one plane, which a rising inlet only makes safer.
  s += "variable zlast equal 0\n";
  s += "variable zc equal \"c_top+" + Num(3.0 * d_max) + "\"\n";
  s += "variable zin equal \"(v_zc>v_zlast)*v_zc+(v_zc<=v_zlast)*v_zlast\"\n";
  s += "variable vmax equal c_vmax\n";
  // Thermo on the last step of every run keeps both computes current between runs.
  s += "thermo_style custom step atoms c_top c_vmax\nthermo 100000000\n";
  s += "thermo_modify lost ignore norm no\nrun 0\n";
  return s;
}

}  // namespace

LiggghtsHeapScriptResult LiggghtsHeapScript(const DemConfig& config,
                                            const plant::MaterialConfig& material, int count,
                                            std::uint64_t seed, const LiggghtsHeapOptions& o,
                                            const std::string& dump_file,
                                            const std::string& end_file) {
  if (count < 1) throw std::invalid_argument("liggghts heap: count must be >= 1");
  const std::vector<double> diameters = ClassDiameters(material);
  const double rho = material.particle_density_kg_per_m3;
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  LiggghtsHeapScriptResult out;
  out.time_step_s =
      o.time_step_s > 0.0 ? o.time_step_s : liggghts::DefaultTimeStep(config, diameters, rho);
  const double dt = out.time_step_s;
  const liggghts::PairTable table =
      liggghts::MakePairTable(config.material, diameters, rho, o.contact, SurfaceKind::kBelt);
  const long interval = std::max(1L, std::lround(o.heap.pour_interval_s / dt));
  std::string s = HeapPreamble(table, dt, d_max);

  const std::vector<int> sequence = PouredClassSequence(material, count, seed);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<Recent> recent;
  const double inlet_radius = 0.75 * d_max;
  double t = 0.0;
  for (std::size_t k = 0; k < sequence.size();) {
    const int c = sequence[k];
    const double r_new = 0.5 * diameters[static_cast<std::size_t>(c)];
    // The pours of the last 0.2 s, where their fall from the inlet puts them now (relative
    // to the inlet plane; they all entered at its height, moving down at 0.3 m/s).
    std::erase_if(recent, [t](const Recent& p) { return t - p.t > 0.2; });
    InletShape inlet;
    inlet.radius_m = inlet_radius;
    inlet.z = 0.0;
    bool placed = false;
    for (const btVector3& at : InletCandidates(inlet, r_new, kInletTriesPerStep, rng)) {
      const double x = static_cast<double>(at.x()), y = static_cast<double>(at.y());
      const bool clear = std::all_of(recent.begin(), recent.end(), [&](const Recent& p) {
        const double age = t - p.t;
        const double dz = 0.3 * age + 0.5 * kGravityMPerS2 * age * age;
        const double dist = std::sqrt((x - p.x) * (x - p.x) + (y - p.y) * (y - p.y) + dz * dz);
        return dist >= r_new + p.radius + kInletClearanceM;
      });
      if (!clear) continue;
      const std::string type = std::to_string(liggghts::ClassType(c));
      const std::string z = k == 0 ? Num(3.0 * d_max) : "${zin}";  // no particle yet: top 0
      const std::string xyz = Num(x) + " " + Num(y) + " " + z;
      s += "create_atoms " + type + " single " + xyz + " units box\n";
      s += "region new sphere " + xyz + " 1e-7 units box\n";
      s += "set region new diameter " + Num(2.0 * r_new) + " density " + Num(rho) +
           " vx 0 vy 0 vz -0.3 property/atom pid " + std::to_string(k + 1) + "\n";
      s += "region new delete\nvariable zlast equal " + z + "\n";
      recent.push_back({x, y, r_new, t});
      out.pour_s = t;
      ++k;
      placed = true;
      break;
    }
    if (!placed) ++out.waits;
    s += "run " + std::to_string(interval) + "\n";
    t += static_cast<double>(interval) * dt;
  }
  out.pours = static_cast<int>(sequence.size());
  const long check = std::max(1L, std::lround(2.5e-3 / dt));
  const long checks =
      std::max(1L, std::lround(o.heap.settle_max_s / (static_cast<double>(check) * dt)));
  s += "variable settle loop " + std::to_string(checks) + "\nlabel settle\n";
  s += "run " + std::to_string(check) + "\n";
  s += "if \"${vmax} < " + Num(o.heap.rest_speed_m_per_s) + "\" then \"jump SELF settled\"\n";
  s += "next settle\njump SELF settle\nlabel settled\n";
  s += "write_dump all custom " + dump_file +
       " f_pid type x y z vx vy vz modify format \"%.0f %d %.10g %.10g %.10g %.10g %.10g "
       "%.10g\"\n";
  s += "print \"" + std::string(liggghts::kEndMarker) + "\" file " + end_file + "\n";
  out.text = std::move(s);
  return out;
}

LiggghtsHeapResult RunLiggghtsHeapTest(const DemConfig& config,
                                       const plant::MaterialConfig& material, int count,
                                       std::uint64_t seed, const LiggghtsHeapOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  LiggghtsHeapResult out;
  const bool temporary = o.work_dir.empty();
  out.dir = temporary ? std::filesystem::temp_directory_path() /
                            ("sampleline_liggghts_heap_" + std::to_string(::getpid()) + "_" +
                             std::to_string(seed))
                      : std::filesystem::path(o.work_dir);
  std::filesystem::remove_all(out.dir);
  std::filesystem::create_directories(out.dir);
  const LiggghtsHeapScriptResult script =
      LiggghtsHeapScript(config, material, count, seed, o, "heap.dump", "heap.end");
  out.waits = script.waits;
  {
    std::ofstream in(out.dir / "heap.in");
    in << script.text;
    if (!in)
      throw std::runtime_error("liggghts heap: cannot write " + (out.dir / "heap.in").string());
  }
  liggghts::LiggghtsConfig lc;
  lc.dem = config;
  lc.max_wall_s = o.max_wall_s;
  const double cpu0 = ChildrenCpuSeconds();
  liggghts::RunLiggghts(lc, out.dir / "heap.in", out.dir,
                        "liggghts heap (seed " + std::to_string(seed) + ")");
  out.cpu_s = ChildrenCpuSeconds() - cpu0;
  if (!std::filesystem::exists(out.dir / "heap.end")) {
    throw std::runtime_error("liggghts heap: the script stopped before its end; log: " +
                             (out.dir / "liggghts.log").string());
  }
  const std::vector<double> diameters = ClassDiameters(material);
  HeapTestResult& heap = out.heap;
  liggghts::ReadDump(out.dir / "heap.dump",
                     {script.pours, script.pours, static_cast<int>(diameters.size()) + 1},
                     [&](const liggghts::DumpFrame& f) {
                       for (const liggghts::DumpAtom& a : f.atoms) {
                         const int c = a.type - liggghts::ClassType(0);
                         if (c < 0 || c >= static_cast<int>(diameters.size())) {
                           throw std::runtime_error("liggghts heap: a particle of the wall type");
                         }
                         const double r = 0.5 * diameters[static_cast<std::size_t>(c)];
                         heap.grains.push_back({a.x[0], a.x[1], a.x[2], r});
                         heap.poured_mass_kg += material.particle_density_kg_per_m3 * 4.0 / 3.0 *
                                                std::numbers::pi * r * r * r;
                       }
                     });
  heap.particles = static_cast<int>(heap.grains.size());
  heap.pour_s = script.pour_s;
  MeasureHeap(heap, HeapSurfaceOptionsFor(material, count));
  heap.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (temporary) std::filesystem::remove_all(out.dir);
  return out;
}

}  // namespace sampleline::dem
