#include "dem/liggghts/pass_outcome.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/contact_law.h"
#include "dem/liggghts/dump_reader.h"

namespace sampleline::dem::liggghts {
namespace {

enum class Fate : std::uint8_t { kUnseen, kInDomain, kSample, kReject };

struct Track {
  Fate fate = Fate::kUnseen;
  std::int64_t last_frame = -1;
  int slow_frames = 0;
  double speed = 0.0;     // relative to the cutter at the last frame it was tracked
  bool in_chute = false;  // passed the lip bottom inside the throat
  Point3 x{};
};

// Path coordinate of the meshes at time t: linear within a slice (constant rate).
struct CutterPath {
  const OutcomeInput& in;
  std::int64_t slices = 0;

  double PositionAt(double t) const {
    const double rel = (t - in.t0_s) / in.slice_s;
    const auto k =
        std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(rel)), 0, slices - 1);
    const double f = rel - static_cast<double>(k);
    const auto ku = static_cast<std::size_t>(k);
    return in.slice_position_m[ku] + f * (in.slice_position_m[ku + 1] - in.slice_position_m[ku]);
  }

  double RateOfSlice(std::int64_t k) const {
    const auto ku = static_cast<std::size_t>(std::clamp<std::int64_t>(k, 0, slices - 1));
    return (in.slice_position_m[ku + 1] - in.slice_position_m[ku]) / in.slice_s;
  }
};

// One atom of frame f (time t; the cutter at `rate` over the slice that ended here) into
// its track: its fate once it is below the lips, else its speed relative to the cutter.
void Observe(const CutterPath& path, const DumpAtom& a, std::int64_t f, double t, double rate,
             std::vector<Track>& tracks) {
  const OutcomeInput& in = path.in;
  const double g = kGravityMPerS2;
  const auto i = static_cast<std::size_t>(a.pid - 1);
  const int cls = in.class_of_pid[i];
  if (a.type != ClassType(cls)) {
    throw std::runtime_error("liggghts dump: particle " + std::to_string(a.pid) + " has type " +
                             std::to_string(a.type) + ", its class is " +
                             std::to_string(ClassType(cls)));
  }
  Track& tr = tracks[i];
  if (tr.last_frame == f)
    throw std::runtime_error("liggghts dump: a particle appears twice in a frame");
  tr.last_frame = f;
  if (tr.fate == Fate::kSample || tr.fate == Fate::kReject) return;
  tr.fate = Fate::kInDomain;
  tr.x = {a.x[0], a.x[1], a.x[2]};
  const double h = -in.lip_bottom_z_m;
  const btVector3 xb(static_cast<btScalar>(a.x[0]), static_cast<btScalar>(a.x[1]),
                     static_cast<btScalar>(a.x[2]));
  if (a.x[2] < -h) {
    // Below the lips, as the Bullet stage: in the throat's footprint it is in the chute,
    // and sample once it has left the resolved chute (below its exit, or out of the
    // footprint); below the lips anywhere else it is reject.
    const btTransform pose = in.cutter->Pose(path.PositionAt(t));
    const bool in_throat = in.cutter->InThroat(pose.invXform(xb));
    if (!tr.in_chute) {
      // First seen below the lip bottom: back along its free fall to z = -h (nothing
      // but the chute is below the lips, which it meets only in the throat), where the
      // Bullet stage decides whether it entered the throat.
      const double down = -a.v[2];
      const double disc = down * down + 2.0 * g * (a.x[2] + h);
      double back = disc >= 0.0 ? (down - std::sqrt(disc)) / g : 0.0;
      back = std::clamp(back, 0.0, in.slice_s);
      const double tc = t - back;
      const btVector3 at(static_cast<btScalar>(a.x[0] - a.v[0] * back),
                         static_cast<btScalar>(a.x[1] - a.v[1] * back), static_cast<btScalar>(-h));
      const btTransform pose_c = in.cutter->Pose(path.PositionAt(tc));
      tr.in_chute = in.cutter->InThroat(pose_c.invXform(at));
      if (!tr.in_chute) {
        tr.fate = Fate::kReject;
        return;
      }
    }
    if (!in_throat || a.x[2] < in.chute_exit_z_m) {
      tr.fate = Fate::kSample;
      return;
    }
    // Still on or above the chute floor: tracked (it may come to rest there).
  }
  const btVector3 vc = in.cutter->VelocityAt(xb, path.PositionAt(t), rate);
  const double rel =
      std::hypot(a.v[0] - static_cast<double>(vc.x()), a.v[1] - static_cast<double>(vc.y()),
                 a.v[2] - static_cast<double>(vc.z()));
  tr.speed = rel;
  tr.slow_frames = rel < in.rest_speed_m_per_s ? tr.slow_frames + 1 : 0;
}

// Every track's fate into the counts, and the particles still in the domain at the last
// frame (the cutter at pose_end) into `left` and `resting`.
void Tally(const OutcomeInput& in, const std::vector<Track>& tracks, std::int64_t last_frame,
           const btTransform& pose_end, PassOutcome& out) {
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const auto c = static_cast<std::size_t>(in.class_of_pid[i]);
    const Track& tr = tracks[i];
    // Created before slice k, a particle is first written at the end of slice k (frame k+1).
    if (tr.fate == Fate::kUnseen && in.entry_slice_of_pid[i] + 1 <= last_frame) {
      throw std::runtime_error("liggghts dump: particle " + std::to_string(i + 1) +
                               " was created but never written (outside the domain?)");
    }
    switch (tr.fate) {
      case Fate::kSample:
        ++out.sample_count[c];
        break;
      case Fate::kReject:
        ++out.reject_count[c];
        break;
      case Fate::kUnseen:
        ++out.flying_count[c];  // created after the last frame: still entering
        break;
      case Fate::kInDomain:
        if (tr.last_frame < last_frame) {
          ++out.reject_count[c];  // left the domain: far from the cutter, as in Bullet
          break;
        }
        {
          const Point3 local = ToPoint(pose_end.invXform(ToBt(tr.x)));
          const bool rests = tr.slow_frames >= in.rest_slices;
          LeftParticle left;
          left.id = i < in.id_of_pid.size() ? in.id_of_pid[i] : -1;
          left.class_index = static_cast<int>(c);
          left.local = local;
          left.speed_m_per_s = tr.speed;
          left.slow_s = static_cast<double>(tr.slow_frames) * in.slice_s;
          left.resting = rests;
          out.left.push_back(left);
          if (rests) {
            out.resting.push_back({static_cast<int>(c), local});
          } else {
            ++out.flying_count[c];
          }
        }
        break;
    }
  }
}

}  // namespace

PassOutcome ClassifyPass(const OutcomeInput& in) {
  const std::size_t n_pid = in.class_of_pid.size();
  const auto slices = static_cast<std::int64_t>(in.slice_position_m.size()) - 1;
  const CutterPath path{in, slices};

  PassOutcome out;
  out.sample_count.assign(in.classes, 0);
  out.reject_count.assign(in.classes, 0);
  out.flying_count.assign(in.classes, 0);
  std::vector<Track> tracks(n_pid);
  std::int64_t last_frame = -1;
  DumpLimits limits;
  limits.max_atoms = static_cast<std::int64_t>(n_pid);
  limits.max_pid = static_cast<std::int64_t>(n_pid);
  limits.max_type = ClassType(static_cast<int>(in.classes) - 1);
  ReadDump(in.dump, limits, [&](const DumpFrame& frame) {
    if (frame.timestep % in.steps_per_slice != 0) return;  // only slice boundaries count
    const std::int64_t f = frame.timestep / in.steps_per_slice;
    // A run's setup may write the frame the previous run ended with again: read it once.
    if (f == last_frame) return;
    if (f > slices) throw std::runtime_error("liggghts dump: frame past the last slice");
    last_frame = f;
    const double t = in.t0_s + static_cast<double>(f) * in.slice_s;
    if (f > 0) {
      out.particle_steps += static_cast<std::int64_t>(frame.atoms.size()) * in.steps_per_slice;
    }
    // The cutter's speed over the slice that ended here (what the particles rode on).
    const double rate = path.RateOfSlice(f - 1);
    for (const DumpAtom& a : frame.atoms) Observe(path, a, f, t, rate, tracks);
  });
  if (last_frame < 0) throw std::runtime_error("liggghts dump " + in.dump.string() + ": no frames");
  out.frames = last_frame + 1;
  out.end_s = in.t0_s + static_cast<double>(last_frame) * in.slice_s;
  const btTransform pose_end = in.cutter->Pose(path.PositionAt(out.end_s));
  Tally(in, tracks, last_frame, pose_end, out);
  return out;
}

}  // namespace sampleline::dem::liggghts
