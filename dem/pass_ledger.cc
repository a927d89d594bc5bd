#include "dem/pass_ledger.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dem/contact_law.h"

namespace sampleline::dem {

EntryKinematics EntryFor(double drop_height_m, double injection_height_m, double r_max_m) {
  const double g = kGravityMPerS2;
  EntryKinematics e;
  e.v_knife_m_per_s = std::sqrt(2.0 * g * drop_height_m);
  e.z_entry_m = std::min(injection_height_m + r_max_m, drop_height_m);
  const double v2 = e.v_knife_m_per_s * e.v_knife_m_per_s - 2.0 * g * e.z_entry_m;
  e.v_entry_m_per_s = std::sqrt(std::max(0.0, v2));
  e.entry_to_knife_s = (e.v_knife_m_per_s - e.v_entry_m_per_s) / g;
  return e;
}

std::string PassName(const plant::CutterPassRequest& r) {
  return std::string(r.geometry.kind == plant::CutterKind::kVezinRotary ? "vezin" : "primary") +
         " cycle " + std::to_string(r.cycle + 1) + " pass " + std::to_string(r.increment + 1);
}

PassTiming TimingOf(const plant::CutterPassRequest& request, const GeneratedStream& stream,
                    double injection_height_m) {
  if (stream.particles.empty()) throw std::logic_error("pass timing: the stream is empty");
  const double g = kGravityMPerS2;
  PassTiming t;
  for (const auto& c : request.material.classes) t.diameters_m.push_back(c.diameter_m);
  for (double d : t.diameters_m) t.r_max_m = std::max(t.r_max_m, 0.5 * d);
  t.entry = EntryFor(request.stream.drop_height_m, injection_height_m, t.r_max_m);
  const double v = t.entry.v_knife_m_per_s;
  const double h = request.geometry.blade_height_m;
  t.clear_s = (std::sqrt(v * v + 2.0 * g * (h + 2.0 * t.r_max_m)) - v) / g;
  t.min_end_s =
      std::max(stream.particles.back().cross_time_s, request.window_end_s) + t.clear_s + 0.005;
  return t;
}

PassFrame::PassFrame(const plant::CutterPassRequest& request, const GeneratedStream& stream,
                     const DemConfig& config)
    : timing(TimingOf(request, stream, config.injection_height_m)),
      cutter(request.geometry, 0.5 * stream.slice_depth_m + config.lip_margin_m),
      path(request.motion),
      chute_exit_z_m(cutter.chute_exit_z_m() - timing.r_max_m) {}

void PassLedger::Validate(const plant::CutterPassRequest& r, const std::string& what) const {
  auto fail = [&](const std::string& why) { throw std::invalid_argument(what + ": " + why); };
  if (r.material.classes.empty()) fail("material has no size classes");
  if (!(r.window_end_s > r.window_start_s)) fail("window must end after it starts");
  if (!(r.stream.width_m > 0.0)) fail("stream width must be > 0");
  if (r.stream.depth_m < 0.0) fail("stream depth must be >= 0");
  if (!(r.stream.drop_height_m >= 0.0)) fail("drop height must be >= 0");
  if (!(r.material.particle_density_kg_per_m3 > 0.0)) fail("particle density must be > 0");
  if (r.motion.empty()) fail("no cutter motion samples");
}

void PassLedger::CheckClasses(const plant::CutterPassRequest& request, double slice_depth_m,
                              const std::string& what, CutterBook* book) const {
  const std::size_t n = request.material.classes.size();
  // What a cutter holds is counted in spheres of its classes: they cannot change under it.
  if (book->class_count != 0 && book->class_count != n) {
    throw std::invalid_argument(what + ": the number of size classes changed between passes (" +
                                std::to_string(book->class_count) + ", now " + std::to_string(n) +
                                ")");
  }
  book->class_count = n;
  // One simulated sphere stands for `multiplicity` plant spheres of its class (1 when the
  // whole stream depth is simulated); fixed for a cutter, for the same reason.
  const double multiplicity =
      request.stream.depth_or_width_m() / SliceDepth(request.stream, slice_depth_m);
  plant::PerClass unit_kg = plant::ClassParticleMasses(request.material);
  for (double& u : unit_kg) u *= multiplicity;
  if (!book->unit_kg.empty() && book->unit_kg != unit_kg) {
    throw std::invalid_argument(
        what + ": the particle masses or the simulated slice changed between passes");
  }
  book->unit_kg = unit_kg;
  if (book->resting_count.empty()) book->resting_count.assign(n, 0);
  if (book->in_flight_count.empty()) book->in_flight_count.assign(n, 0);
  if (book->remainder_kg.empty()) book->remainder_kg.assign(n, 0.0);
}

PassBooks PassLedger::Open(const plant::CutterPassRequest& request, const DemConfig& config) {
  PassBooks books;
  books.wall_start = std::chrono::steady_clock::now();
  books.kind = request.geometry.kind;
  books.what = engine_ + " pass (" + PassName(request) + ")";
  Validate(request, books.what);
  const bool rotary = books.kind == plant::CutterKind::kVezinRotary;
  books.slice_depth_m = rotary ? config.vezin_slice_depth_m : config.primary_slice_depth_m;
  CutterBook& book = books_[books.kind];
  CheckClasses(request, books.slice_depth_m, books.what, &book);
  const std::size_t n = book.class_count;

  books.resting_before = book.resting_count;
  books.held_before = book.in_flight_count;
  for (std::size_t c = 0; c < n; ++c) books.held_before[c] += book.resting_count[c];
  books.remainder_before = book.remainder_kg;
  // Fell while the cutter was away from the stream.
  books.reject = book.in_flight_count;
  book.in_flight_count.assign(n, 0);
  books.sample.assign(n, 0);
  books.resting.assign(n, 0);
  books.flying.assign(n, 0);

  const kernel::RandomStreams streams(request.seed);
  kernel::RandomEngine rng = streams.Stream("dem.stream");
  books.redraw_rng = streams.Stream("dem.stream.redraw");
  books.stream =
      GenerateStream(request, books.slice_depth_m, book.remainder_kg, next_id_, rng,
                     {config.stream_model, config.discharge, config.material.restitution});
  book.remainder_kg = books.stream.remainder_kg;
  next_id_ += static_cast<std::int64_t>(books.stream.particles.size());
  return books;
}

plant::CutterPassResult PassLedger::Close(const PassBooks& books) {
  CutterBook& book = books_.at(books.kind);
  const std::size_t n = book.class_count;
  if (books.sample.size() != n || books.reject.size() != n || books.resting.size() != n ||
      books.flying.size() != n) {
    throw std::logic_error(books.what + ": the engine's counts are not one per class");
  }
  book.resting_count = books.resting;
  book.in_flight_count = books.flying;

  plant::CutterPassResult result;
  result.model = engine_;
  result.fed_kg = books.stream.fed_kg;
  result.sample_count = books.sample;
  result.reject_count = books.reject;
  result.sample_kg.assign(n, 0.0);
  result.reject_kg.assign(n, 0.0);
  result.resting_kg.assign(n, 0.0);
  result.in_flight_kg.assign(n, 0.0);
  for (std::size_t c = 0; c < n; ++c) {
    // Every sphere held or fed is somewhere now, exactly.
    if (books.held_before[c] + books.stream.count[c] !=
        books.sample[c] + books.reject[c] + books.resting[c] + books.flying[c]) {
      throw std::logic_error(books.what + ": particles not conserved for class " +
                             std::to_string(c));
    }
    // Masses from counts: every sphere weighs one sphere of its class (times the slice
    // multiplicity); the mass is conserved too.
    const double unit = book.unit_kg[c];
    result.sample_kg[c] = static_cast<double>(books.sample[c]) * unit;
    result.reject_kg[c] = static_cast<double>(books.reject[c]) * unit;
    result.resting_kg[c] = static_cast<double>(books.resting[c]) * unit;
    result.in_flight_kg[c] = static_cast<double>(books.flying[c]) * unit + book.remainder_kg[c];
    const double in = result.fed_kg[c] + static_cast<double>(books.held_before[c]) * unit +
                      books.remainder_before[c];
    const double out =
        result.sample_kg[c] + result.reject_kg[c] + result.resting_kg[c] + result.in_flight_kg[c];
    if (std::fabs(in - out) > 1e-9 * std::max(1e-3, in)) {
      throw std::logic_error(books.what + ": mass not conserved for class " + std::to_string(c) +
                             ": in " + std::to_string(in) + " kg, out " + std::to_string(out) +
                             " kg");
    }
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - books.wall_start).count();
  return result;
}

plant::CycleEndResult PassLedger::EndCycle(plant::CutterKind kind, std::size_t class_count) {
  plant::CycleEndResult end{plant::PerClass(class_count, 0.0), plant::PerClass(class_count, 0.0),
                            plant::PerClass(class_count, 0.0)};
  const auto it = books_.find(kind);
  if (it == books_.end() || it->second.class_count == 0) return end;
  CutterBook& book = it->second;
  if (book.class_count != class_count) {
    throw std::invalid_argument(engine_ + ": EndCycle with " + std::to_string(class_count) +
                                " classes, the passes had " + std::to_string(book.class_count));
  }
  for (std::size_t c = 0; c < class_count; ++c) {
    end.reject_kg[c] = static_cast<double>(book.in_flight_count[c]) * book.unit_kg[c];
    book.in_flight_count[c] = 0;
    end.carried_kg[c] = book.remainder_kg[c];
    // A sphere at a time, not count times mass: the sum the Bullet stage made over its
    // resting particles before the ledger, so the carried mass stays the same bit for bit.
    for (std::int64_t k = 0; k < book.resting_count[c]; ++k) end.carried_kg[c] += book.unit_kg[c];
  }
  return end;
}

}  // namespace sampleline::dem
