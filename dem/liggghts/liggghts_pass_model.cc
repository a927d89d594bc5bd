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
#include "dem/pass_ledger.h"
#include "dem/stream_generator.h"

namespace sampleline::dem::liggghts {
namespace {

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

// Steps 3 to 5 of a pass (liggghts_pass_model.h) as one LIGGGHTS process: its input (the
// script and the walls' meshes), its run, and its dump classified into the pass's books
// (pass_ledger.h).
class ScriptedPass {
 public:
  ScriptedPass(const LiggghtsConfig& config, const plant::CutterPassRequest& request,
               PassBooks& books, LiggghtsPassCost& cost);
  /// In `dir`; the particles resting at the end replace `resting`.
  void Run(const std::filesystem::path& dir, std::vector<HeldParticle>* resting);

 private:
  /// The script's slices, timing and rest criterion, and the entries (`resting` put back).
  void Plan(std::vector<HeldParticle>* resting);
  void WriteInput(const std::filesystem::path& dir);
  void RunEngine(const std::filesystem::path& dir);
  void Classify(const std::filesystem::path& dir, std::vector<HeldParticle>* resting);

  const LiggghtsConfig& config_;
  const DemConfig& dem_;
  const plant::CutterPassRequest& request_;
  PassBooks& books_;
  LiggghtsPassCost& cost_;
  const GeneratedStream& gen_;
  const PassFrame frame_;  // timing, cutter, path
  const double t0_;
  PassScript script_;
  double slice_s_ = 0.0;
  int slices_ = 0;
  std::vector<double> positions_;  // the cutter's at every slice boundary
  EntryPlan plan_;
  std::vector<int> entry_slice_;  // pid - 1 -> the slice it enters before
};

// From the first entry (or the window start): each particle enters the entry plane on its
// own trajectory.
double FirstEntry(const GeneratedStream& gen, double z_entry_m, double window_start_s) {
  double t0 = window_start_s;
  for (const StreamParticle& sp : gen.particles) {
    t0 = std::min(t0, sp.cross_time_s - StateAbove(sp, z_entry_m).lead_s);
  }
  return t0;
}

ScriptedPass::ScriptedPass(const LiggghtsConfig& config, const plant::CutterPassRequest& request,
                           PassBooks& books, LiggghtsPassCost& cost)
    : config_(config),
      dem_(config.dem),
      request_(request),
      books_(books),
      cost_(cost),
      gen_(books.stream),
      frame_(request, books.stream, config.dem),
      t0_(FirstEntry(gen_, frame_.timing.entry.z_entry_m, request.window_start_s)) {}

void ScriptedPass::Run(const std::filesystem::path& dir, std::vector<HeldParticle>* resting) {
  Plan(resting);
  WriteInput(dir);
  RunEngine(dir);
  Classify(dir, resting);
}

void ScriptedPass::Plan(std::vector<HeldParticle>* resting) {
  const std::vector<double>& diameters = frame_.timing.diameters_m;
  const double h = request_.geometry.blade_height_m;
  script_.rotary = books_.kind == plant::CutterKind::kVezinRotary;
  script_.density_kg_per_m3 = request_.material.particle_density_kg_per_m3;
  script_.table = MakePairTable(dem_.material, diameters, script_.density_kg_per_m3);
  script_.time_step_s = config_.time_step_s > 0.0
                            ? config_.time_step_s
                            : DefaultTimeStep(dem_, diameters, script_.density_kg_per_m3);
  script_.steps_per_slice =
      std::max(1, static_cast<int>(std::lround(config_.slice_s / script_.time_step_s)));
  slice_s_ = script_.steps_per_slice * script_.time_step_s;
  // Until the last particle has had time to fall through the lips; then settling, at most
  // settle_max_s.
  script_.first_settle = static_cast<int>(std::ceil((frame_.timing.min_end_s - t0_) / slice_s_));
  slices_ = script_.first_settle + static_cast<int>(std::ceil(dem_.settle_max_s / slice_s_));
  // The Bullet stage's rest criterion is rest_steps of its own step: the same duration.
  script_.rest_slices =
      std::max(1, static_cast<int>(std::ceil(dem_.rest_steps * dem_.time_step_s / slice_s_)));
  script_.rest_speed_m_per_s = dem_.rest_speed_m_per_s;
  // Particles in the chute may come to rest there: the rest check reaches its exit.
  script_.rest_floor_z_m = std::min(-h, frame_.chute_exit_z_m);

  for (int k = 0; k <= slices_; ++k) positions_.push_back(frame_.path.Position(t0_ + k * slice_s_));
  const double to_rate = script_.rotary ? 1.0 / request_.geometry.centre_radius_m : 1.0;
  EntryPlanInput in{&gen_,
                    resting,
                    &frame_.cutter,
                    &frame_.path,
                    &request_.stream,
                    diameters,
                    frame_.timing.entry,
                    t0_,
                    slice_s_,
                    slices_};
  plan_ = PlanEntries(in, books_.redraw_rng);
  resting->clear();
  script_.slices.resize(static_cast<std::size_t>(slices_));
  for (int k = 0; k < slices_; ++k) {
    auto& sl = script_.slices[static_cast<std::size_t>(k)];
    sl.cutter_rate = (positions_[k + 1] - positions_[k]) / slice_s_ * to_rate;
    sl.enter = plan_.per_slice[static_cast<std::size_t>(k)];
    for (const auto& p : sl.enter) {
      entry_slice_.resize(static_cast<std::size_t>(p.pid), k);
    }
  }
  script_.box =
      Domain(frame_.cutter, positions_, plan_, frame_.timing.entry.z_entry_m + 0.05, slice_s_);
}

void ScriptedPass::WriteInput(const std::filesystem::path& dir) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const btTransform pose0 = frame_.cutter.Pose(positions_.front());
  const auto walls = Walls(frame_.cutter);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    std::vector<Point3> corners;
    for (const auto& p : *walls[w]) corners.push_back(ToPoint(pose0 * p));
    const std::string name = w < 2 ? "lip" + std::to_string(w) : "chute";
    WriteAsciiStl(ConvexHullSurface(corners), name, dir / (name + ".stl"));
    script_.mesh_files.push_back(name + ".stl");
  }
  std::ofstream out(dir / "pass.in");
  out << PassScriptText(script_);
  if (!out) throw std::runtime_error(books_.what + ": cannot write " + (dir / "pass.in").string());
}

void ScriptedPass::RunEngine(const std::filesystem::path& dir) {
  const auto run_start = std::chrono::steady_clock::now();
  RunLiggghts(config_, dir / "pass.in", dir, books_.what);
  cost_.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
  // The marker file, not the log: on several ranks the log is mpirun's forwarding of
  // the ranks' output, which may lose its last lines (pass_script.h).
  if (!LogHasLine(dir / script_.end_file, kEndMarker)) {
    throw std::runtime_error(books_.what + ": LIGGGHTS stopped before the end of its script (no " +
                             script_.end_file + "); log: " + (dir / "liggghts.log").string());
  }
}

void ScriptedPass::Classify(const std::filesystem::path& dir, std::vector<HeldParticle>* resting) {
  OutcomeInput oi;
  oi.dump = dir / script_.dump_file;
  oi.cutter = &frame_.cutter;
  oi.slice_position_m = positions_;
  oi.class_of_pid = plan_.class_of_pid;
  oi.entry_slice_of_pid = entry_slice_;
  // pid 1..held are the held particles, then the stream's in its order (entry_plan.h).
  oi.id_of_pid.assign(plan_.class_of_pid.size(), -1);
  const std::size_t held = plan_.class_of_pid.size() - gen_.particles.size();
  for (std::size_t k = 0; k < gen_.particles.size(); ++k) {
    oi.id_of_pid[held + k] = gen_.particles[k].id;
  }
  oi.classes = books_.sample.size();
  oi.steps_per_slice = script_.steps_per_slice;
  oi.t0_s = t0_;
  oi.slice_s = slice_s_;
  oi.lip_bottom_z_m = -request_.geometry.blade_height_m;
  oi.chute_exit_z_m = frame_.chute_exit_z_m;
  oi.rest_speed_m_per_s = dem_.rest_speed_m_per_s;
  oi.rest_slices = script_.rest_slices;
  PassOutcome po;
  try {
    po = ClassifyPass(oi);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(books_.what + ": " + e.what());
  }
  for (std::size_t c = 0; c < oi.classes; ++c) {
    books_.sample[c] += po.sample_count[c];
    books_.reject[c] += po.reject_count[c];
    books_.flying[c] += po.flying_count[c];
  }
  for (const auto& r : po.resting) ++books_.resting[static_cast<std::size_t>(r.class_index)];
  *resting = po.resting;
  cost_.particles = static_cast<std::int64_t>(plan_.class_of_pid.size());
  cost_.redraws = plan_.redraws;
  cost_.time_step_s = script_.time_step_s;
  cost_.steps = (po.frames - 1) * script_.steps_per_slice;
  cost_.particle_steps = po.particle_steps;
  cost_.simulated_s = po.end_s - t0_;
  cost_.dir = dir;
  cost_.left = std::move(po.left);
  std::vector<double> radii;
  for (double d : frame_.timing.diameters_m) radii.push_back(0.5 * d);
  PlaceLeftovers(frame_.cutter, radii, &cost_.left);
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
  const auto it = resting_.find(kind);
  return it == resting_.end() ? kNone : it->second;
}

std::filesystem::path LiggghtsPassModel::PassDir(const plant::CutterPassRequest& r) const {
  std::string name = PassName(r);
  std::replace(name.begin(), name.end(), ' ', '_');
  return work_root_ / name;
}

plant::CycleEndResult LiggghtsPassModel::EndCycle(plant::CutterKind kind, std::size_t class_count) {
  // What rests stays on the parked cutter: only the books change.
  return ledger_.EndCycle(kind, class_count);
}

plant::CutterPassResult LiggghtsPassModel::Pass(const plant::CutterPassRequest& request) {
  if (!(request.stream.drop_height_m > 0.0)) {
    // Stricter than the ledger's >= 0, as this engine has always been.
    throw std::invalid_argument("liggghts pass (" + PassName(request) +
                                "): drop height must be > 0");
  }
  cost_ = LiggghtsPassCost{};
  PassBooks books = ledger_.Open(request, config_.dem);
  std::vector<HeldParticle>& resting = resting_[request.geometry.kind];
  if (books.stream.particles.empty()) {
    books.KeepResting();  // nothing falls: nothing disturbs the material on the lips
  } else {
    const std::filesystem::path dir = PassDir(request);
    ScriptedPass(config_, request, books, cost_).Run(dir, &resting);
    if (!config_.keep_files) std::filesystem::remove_all(dir);
  }
  return ledger_.Close(books);
}

}  // namespace sampleline::dem::liggghts
