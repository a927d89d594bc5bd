#include "dem/liggghts/liggghts_pass_model.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "dem/contact_law.h"
#include "dem/liggghts/contact_mapping.h"
#include "dem/liggghts/convex_mesh.h"
#include "dem/liggghts/launcher.h"
#include "dem/liggghts/pass_outcome.h"
#include "dem/liggghts/pass_script.h"
#include "dem/stream_generator.h"

namespace sampleline::dem::liggghts {
namespace {

std::string PassName(const plant::CutterPassRequest& r) {
  // Cycle and pass numbered from 1, as people read them (docs/outputs.md).
  return std::string(r.geometry.kind == plant::CutterKind::kVezinRotary ? "vezin" : "primary") +
         " cycle " + std::to_string(r.cycle + 1) + " pass " + std::to_string(r.increment + 1);
}

void Check(const plant::CutterPassRequest& r) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("liggghts pass (" + PassName(r) + "): " + what);
  };
  if (r.material.classes.empty()) fail("material has no size classes");
  if (!(r.window_end_s > r.window_start_s)) fail("window must end after it starts");
  if (!(r.stream.width_m > 0.0)) fail("stream width must be > 0");
  if (r.stream.depth_m < 0.0) fail("stream depth must be >= 0");
  if (!(r.stream.drop_height_m > 0.0)) fail("drop height must be > 0");
  if (!(r.material.particle_density_kg_per_m3 > 0.0)) fail("particle density must be > 0");
  if (r.motion.empty()) fail("no cutter motion samples");
}

// The cutter's walls, as the Bullet stage builds them: the two lips and the sample chute.
std::array<const std::vector<btVector3>*, 3> Walls(const CutterModel& cutter) {
  return {&cutter.lips()[0], &cutter.lips()[1], &cutter.chute()};
}

// The domain: every wall corner over the pass and every entry point, with room around
// (a particle that leaves it is reject, as one far from the cutter is in the Bullet stage).
std::array<double, 6> Domain(const CutterModel& cutter, const std::vector<double>& positions,
                             const EntryPlan& plan, double z_top, double slice_s) {
  // Below the lips: room for a particle to be written at least once after it passed the lip
  // bottom (30 mm, and two slices' fall at 4 m/s) before it leaves the domain.
  // The chute's exit is as low as, or below, the lip bottom.
  const double below = 0.03 + 2.0 * 4.0 * slice_s;
  const double bottom = std::min(-cutter.blade_height_m(), cutter.chute_exit_z_m()) - below;
  std::array<double, 6> b{1e30, -1e30, 1e30, -1e30, bottom, z_top};
  auto grow = [&](const Point3& p) {
    b[0] = std::min(b[0], p[0]);
    b[1] = std::max(b[1], p[0]);
    b[2] = std::min(b[2], p[1]);
    b[3] = std::max(b[3], p[1]);
    b[5] = std::max(b[5], p[2] + 0.02);
  };
  const std::size_t stride = std::max<std::size_t>(1, positions.size() / 64);
  for (std::size_t k = 0; k < positions.size(); k += stride) {
    for (const auto& wall : Walls(cutter)) {
      for (const auto& p : *wall) grow(ToPoint(cutter.Pose(positions[k]) * p));
    }
  }
  for (const auto& wall : Walls(cutter)) {
    for (const auto& p : *wall) grow(ToPoint(cutter.Pose(positions.back()) * p));
  }
  for (const auto& slice : plan.per_slice) {
    for (const auto& p : slice) grow(p.x);
  }
  const double margin = 0.1;
  b[0] -= margin;
  b[1] += margin;
  b[2] -= margin;
  b[3] += margin;
  return b;
}

}  // namespace

LiggghtsPassModel::LiggghtsPassModel(LiggghtsConfig config) : config_(std::move(config)) {
  if (config_.ranks < 1 || config_.ranks > 4096) {
    throw std::invalid_argument("liggghts: ranks must be in [1, 4096], got " +
                                std::to_string(config_.ranks));
  }
  if (config_.time_step_s < 0.0 || config_.time_step_s > 1e-3 || !(config_.slice_s > 0.0) ||
      !(config_.max_wall_s > 0.0)) {
    throw std::invalid_argument(
        "liggghts: time step in [0, 1e-3] s (0: automatic), slice and "
        "wall-time limit > 0");
  }
  if (!config_.hostfile.empty() &&
      (config_.hostfile.front() == '-' || !std::filesystem::is_regular_file(config_.hostfile))) {
    throw std::invalid_argument("liggghts: hostfile '" + config_.hostfile +
                                "' is not a file (an Open MPI hostfile: one host per line)");
  }
  const DemConfig& d = config_.dem;
  if (!(d.injection_height_m > 0.0) || d.rest_steps < 1 || !(d.settle_max_s >= 0.0) ||
      !(d.time_step_s > 0.0)) {
    throw std::invalid_argument("liggghts: injection height, rest steps, Bullet step > 0");
  }
  if (config_.work_dir.empty()) {
    std::string tmpl =
        (std::filesystem::temp_directory_path() / "sampleline_liggghts_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("liggghts: cannot make a temporary folder");
    work_root_ = tmpl;
  } else {
    work_root_ = config_.work_dir;
    std::filesystem::create_directories(work_root_);
  }
}

LiggghtsPassModel::~LiggghtsPassModel() {
  std::error_code ec;
  // Passes that succeeded leave nothing behind unless kept: an empty folder goes too.
  if (std::filesystem::is_empty(work_root_, ec)) std::filesystem::remove(work_root_, ec);
}

const std::vector<HeldParticle>& LiggghtsPassModel::resting(plant::CutterKind kind) const {
  static const std::vector<HeldParticle> kNone;
  const auto it = states_.find(kind);
  return it == states_.end() ? kNone : it->second.resting;
}

std::filesystem::path LiggghtsPassModel::PassDir(const plant::CutterPassRequest& r) const {
  std::string name = PassName(r);
  std::replace(name.begin(), name.end(), ' ', '_');
  return work_root_ / name;
}

plant::CutterPassResult LiggghtsPassModel::Pass(const plant::CutterPassRequest& request) {
  const auto wall_start = std::chrono::steady_clock::now();
  Check(request);
  const std::string what = "liggghts pass (" + PassName(request) + ")";
  cost_ = LiggghtsPassCost{};
  const plant::MaterialConfig& material = request.material;
  const std::size_t n = material.classes.size();
  CutterState& state = states_[request.geometry.kind];
  const bool rotary = request.geometry.kind == plant::CutterKind::kVezinRotary;
  const DemConfig& dem = config_.dem;
  const double slice_cfg = rotary ? dem.vezin_slice_depth_m : dem.primary_slice_depth_m;

  // One simulated sphere stands for (stream depth / simulated slice) plant spheres.
  const double depth =
      request.stream.depth_m > 0.0 ? request.stream.depth_m : request.stream.width_m;
  plant::PerClass unit_kg = plant::ClassParticleMasses(material);
  for (double& u : unit_kg) u *= depth / SliceDepth(request.stream, slice_cfg);
  if (!state.unit_kg.empty() && state.unit_kg != unit_kg) {
    throw std::invalid_argument(what +
                                ": the classes, masses or simulated slice changed between passes");
  }
  state.unit_kg = unit_kg;
  if (state.in_flight_count.empty()) state.in_flight_count.assign(n, 0);
  if (state.remainder_kg.empty()) state.remainder_kg.assign(n, 0.0);

  // What this cutter held before the pass, and what was in flight goes to reject now.
  std::vector<std::int64_t> held_before = state.in_flight_count;
  for (const auto& r : state.resting) ++held_before[static_cast<std::size_t>(r.class_index)];
  const plant::PerClass remainder_before = state.remainder_kg;
  std::vector<std::int64_t> sample(n, 0), reject = state.in_flight_count, flying(n, 0),
                                          resting_n(n, 0);
  state.in_flight_count.assign(n, 0);

  const kernel::RandomStreams streams(request.seed);
  kernel::RandomEngine rng = streams.Stream("dem.stream");
  kernel::RandomEngine redraw_rng = streams.Stream("dem.stream.redraw");
  // The Bullet stage's stream (bullet_pass_model.cc): same generator, options and seed.
  const GeneratedStream gen =
      GenerateStream(request, slice_cfg, state.remainder_kg, next_id_, rng,
                     {dem.stream_model, dem.discharge, dem.material.restitution});
  state.remainder_kg = gen.remainder_kg;
  next_id_ += static_cast<std::int64_t>(gen.particles.size());

  if (gen.particles.empty()) {
    // Nothing falls: nothing disturbs the material on the lips (as in the Bullet stage).
    for (const auto& r : state.resting) ++resting_n[static_cast<std::size_t>(r.class_index)];
  } else {
    std::vector<double> diameters;
    for (const auto& c : material.classes) diameters.push_back(c.diameter_m);
    const double r_max = 0.5 * *std::max_element(diameters.begin(), diameters.end());
    const CutterModel cutter(request.geometry, 0.5 * gen.slice_depth_m + dem.lip_margin_m);
    const MotionPath path(request.motion);
    const EntryKinematics entry =
        EntryFor(request.stream.drop_height_m, dem.injection_height_m, r_max);
    const double g = kGravityMPerS2;
    const double h = request.geometry.blade_height_m;
    // From the first entry (or the window start) until the last particle has had time to
    // fall through the lips; then settling, at most settle_max_s.
    double t0 = request.window_start_s;
    for (const StreamParticle& sp : gen.particles) {
      t0 = std::min(t0, sp.cross_time_s - StateAbove(sp, entry.z_entry_m).lead_s);
    }
    const double v = entry.v_knife_m_per_s;
    const double t_clear = (std::sqrt(v * v + 2.0 * g * (h + 2.0 * r_max)) - v) / g;
    const double t_min_end =
        std::max(gen.particles.back().cross_time_s, request.window_end_s) + t_clear + 0.005;

    PassScript script;
    script.rotary = rotary;
    script.density_kg_per_m3 = material.particle_density_kg_per_m3;
    script.table = MakePairTable(dem.material, diameters, script.density_kg_per_m3);
    script.time_step_s = config_.time_step_s > 0.0
                             ? config_.time_step_s
                             : DefaultTimeStep(dem, diameters, script.density_kg_per_m3);
    script.steps_per_slice =
        std::max(1, static_cast<int>(std::lround(config_.slice_s / script.time_step_s)));
    const double slice_s = script.steps_per_slice * script.time_step_s;
    script.first_settle = static_cast<int>(std::ceil((t_min_end - t0) / slice_s));
    const int slices =
        script.first_settle + static_cast<int>(std::ceil(dem.settle_max_s / slice_s));
    // The Bullet stage's rest criterion is rest_steps of its own step: the same duration.
    script.rest_slices =
        std::max(1, static_cast<int>(std::ceil(dem.rest_steps * dem.time_step_s / slice_s)));
    script.rest_speed_m_per_s = dem.rest_speed_m_per_s;
    // Particles in the chute may come to rest there: the rest check reaches its exit.
    const double z_exit = cutter.chute_exit_z_m() - r_max;
    script.rest_floor_z_m = std::min(-h, z_exit);

    std::vector<double> positions;
    for (int k = 0; k <= slices; ++k) positions.push_back(path.Position(t0 + k * slice_s));
    const double to_rate = rotary ? 1.0 / request.geometry.centre_radius_m : 1.0;
    EntryPlanInput in{&gen,      &state.resting, &cutter, &path,   &request.stream,
                      diameters, entry,          t0,      slice_s, slices};
    const EntryPlan plan = PlanEntries(in, redraw_rng);
    state.resting.clear();
    script.slices.resize(static_cast<std::size_t>(slices));
    std::vector<int> entry_slice;
    for (int k = 0; k < slices; ++k) {
      auto& sl = script.slices[static_cast<std::size_t>(k)];
      sl.cutter_rate = (positions[k + 1] - positions[k]) / slice_s * to_rate;
      sl.enter = plan.per_slice[static_cast<std::size_t>(k)];
      for (const auto& p : sl.enter) {
        entry_slice.resize(static_cast<std::size_t>(p.pid), k);
      }
    }
    script.box = Domain(cutter, positions, plan, entry.z_entry_m + 0.05, slice_s);

    const std::filesystem::path dir = PassDir(request);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const btTransform pose0 = cutter.Pose(positions.front());
    const auto walls = Walls(cutter);
    for (std::size_t w = 0; w < walls.size(); ++w) {
      std::vector<Point3> corners;
      for (const auto& p : *walls[w]) corners.push_back(ToPoint(pose0 * p));
      const std::string name = w < 2 ? "lip" + std::to_string(w) : "chute";
      WriteAsciiStl(ConvexHullSurface(corners), name, dir / (name + ".stl"));
      script.mesh_files.push_back(name + ".stl");
    }
    {
      std::ofstream out(dir / "pass.in");
      out << PassScriptText(script);
      if (!out) throw std::runtime_error(what + ": cannot write " + (dir / "pass.in").string());
    }
    const auto run_start = std::chrono::steady_clock::now();
    RunLiggghts(config_, dir / "pass.in", dir, what);
    cost_.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    // The marker file, not the log: on several ranks the log is mpirun's forwarding of
    // the ranks' output, which may lose its last lines (pass_script.h).
    if (!LogHasLine(dir / script.end_file, kEndMarker)) {
      throw std::runtime_error(what + ": LIGGGHTS stopped before the end of its script (no " +
                               script.end_file + "); log: " + (dir / "liggghts.log").string());
    }
    OutcomeInput oi;
    oi.dump = dir / script.dump_file;
    oi.cutter = &cutter;
    oi.slice_position_m = positions;
    oi.class_of_pid = plan.class_of_pid;
    oi.entry_slice_of_pid = entry_slice;
    // pid 1..held are the held particles, then the stream's in its order (entry_plan.h).
    oi.id_of_pid.assign(plan.class_of_pid.size(), -1);
    const std::size_t held = plan.class_of_pid.size() - gen.particles.size();
    for (std::size_t k = 0; k < gen.particles.size(); ++k) {
      oi.id_of_pid[held + k] = gen.particles[k].id;
    }
    oi.classes = n;
    oi.steps_per_slice = script.steps_per_slice;
    oi.t0_s = t0;
    oi.slice_s = slice_s;
    oi.lip_bottom_z_m = -h;
    oi.chute_exit_z_m = z_exit;
    oi.rest_speed_m_per_s = dem.rest_speed_m_per_s;
    oi.rest_slices = script.rest_slices;
    PassOutcome po;
    try {
      po = ClassifyPass(oi);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(what + ": " + e.what());
    }
    for (std::size_t c = 0; c < n; ++c) {
      sample[c] += po.sample_count[c];
      reject[c] += po.reject_count[c];
      flying[c] += po.flying_count[c];
    }
    for (const auto& r : po.resting) ++resting_n[static_cast<std::size_t>(r.class_index)];
    state.resting = po.resting;
    cost_.particles = static_cast<std::int64_t>(plan.class_of_pid.size());
    cost_.redraws = plan.redraws;
    cost_.time_step_s = script.time_step_s;
    cost_.steps = (po.frames - 1) * script.steps_per_slice;
    cost_.particle_steps = po.particle_steps;
    cost_.simulated_s = po.end_s - t0;
    cost_.dir = dir;
    cost_.left = std::move(po.left);
    std::vector<double> radii;
    for (double d : diameters) radii.push_back(0.5 * d);
    PlaceLeftovers(cutter, radii, &cost_.left);
    if (!config_.keep_files) std::filesystem::remove_all(dir);
  }
  state.in_flight_count = flying;

  plant::CutterPassResult result;
  result.model = "liggghts";
  result.fed_kg = gen.fed_kg;
  result.sample_count = sample;
  result.reject_count = reject;
  for (std::size_t c = 0; c < n; ++c) {
    // Conservation (always on): every particle held or fed is somewhere now, exactly.
    if (held_before[c] + gen.count[c] != sample[c] + reject[c] + resting_n[c] + flying[c]) {
      throw std::logic_error(what + ": particles not conserved for class " + std::to_string(c));
    }
    const double u = state.unit_kg[c];
    result.sample_kg.push_back(static_cast<double>(sample[c]) * u);
    result.reject_kg.push_back(static_cast<double>(reject[c]) * u);
    result.resting_kg.push_back(static_cast<double>(resting_n[c]) * u);
    result.in_flight_kg.push_back(static_cast<double>(flying[c]) * u + state.remainder_kg[c]);
    const double in = gen.fed_kg[c] + static_cast<double>(held_before[c]) * u + remainder_before[c];
    const double out =
        result.sample_kg[c] + result.reject_kg[c] + result.resting_kg[c] + result.in_flight_kg[c];
    if (std::fabs(in - out) > 1e-9 * std::max(1e-3, in)) {
      throw std::logic_error(what + ": mass not conserved for class " + std::to_string(c));
    }
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace sampleline::dem::liggghts
