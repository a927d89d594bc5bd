#include "messaging/pile_tracker.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sampleline::messaging {
namespace {

// A published step: 1 % of the belt (see the header).
constexpr double kStepFraction = 0.01;

double FrontOf(const plant::PileProfileEvent& p) {
  return p.first_cell_m + p.cell_length_m * static_cast<double>(p.cells_kg.size());
}

}  // namespace

PileTracker::PileTracker(std::vector<BeltGeometry> belts) {
  for (BeltGeometry& geometry : belts) {
    Belt belt;
    belt.geometry = std::move(geometry);
    belts_.push_back(std::move(belt));
  }
}

PileTracker::Belt* PileTracker::Find(const std::string& name) {
  for (Belt& belt : belts_) {
    if (belt.geometry.name == name) return &belt;
  }
  return nullptr;
}

plant::PileProfileEvent PileTracker::Empty(const std::string& belt, kernel::SimTime time) {
  plant::PileProfileEvent e;
  e.time = time;
  e.belt = belt;
  return e;
}

plant::PileProfileEvent PileTracker::Moved(const plant::PileProfileEvent& profile, double shift_m,
                                           double head_m) {
  plant::PileProfileEvent moved = profile;
  moved.first_cell_m += shift_m;
  moved.cells_kg.clear();
  for (std::size_t i = 0; i < profile.cells_kg.size(); ++i) {
    const double start = moved.first_cell_m + moved.cell_length_m * static_cast<double>(i);
    if (start >= head_m) break;  // over the head pulley: gone on
    plant::PerClass cell = profile.cells_kg[i];
    const double end = start + moved.cell_length_m;
    if (end > head_m && moved.cell_length_m > 0.0) {
      // Part of the cell has passed the head: the part still on the belt, with the cell's
      // mass spread evenly along it (the model's cells are uniform).
      const double on_belt = (head_m - start) / moved.cell_length_m;
      for (double& kg : cell) kg *= on_belt;
    }
    moved.cells_kg.push_back(std::move(cell));
  }
  return moved;
}

std::vector<plant::PileProfileEvent> PileTracker::OnProfile(
    const plant::PileProfileEvent& profile) {
  std::vector<plant::PileProfileEvent> out;
  Belt* belt = Find(profile.belt);
  if (!belt) {
    out.push_back(profile);
    return out;
  }
  // The burden landed here: it has left the belt upstream, if that one's burden had
  // reached its head pulley (a burden laid there since is another one).
  const auto index = static_cast<std::size_t>(belt - belts_.data());
  if (index > 0) {
    Belt& upstream = belts_[index - 1];
    if (upstream.profile && FrontOf(*upstream.profile) + upstream.published_shift_m >=
                                upstream.geometry.length_m - 1e-6) {
      upstream.profile.reset();
      out.push_back(Empty(upstream.geometry.name, profile.time));
    }
  }
  double total = 0.0;
  for (const plant::PerClass& cell : profile.cells_kg) {
    for (double kg : cell) total += kg;
  }
  if (total > 0.0) {
    belt->profile = profile;
    belt->published_shift_m = 0.0;
    belt->travel_at_profile_m.reset();
    if (belt->travel_m) {
      // The travel at the profile's instant, from the latest belt sample.
      const double dt = profile.time.seconds() - belt->travel_time_s;
      belt->travel_at_profile_m =
          *belt->travel_m + (belt->running ? belt->speed_m_per_s * dt : 0.0);
    }
  } else {
    belt->profile.reset();
  }
  out.push_back(profile);
  return out;
}

std::optional<plant::PileProfileEvent> PileTracker::OnStationState(
    const plant::StationStateEvent& state) {
  Belt* belt = Find(state.station);
  if (!belt) return std::nullopt;
  belt->travel_m = state.position;
  belt->speed_m_per_s = state.speed;
  belt->travel_time_s = state.time.seconds();
  belt->running = state.mode == plant::StationMode::kRunning;
  if (!belt->profile) return std::nullopt;
  if (!belt->travel_at_profile_m) {
    belt->travel_at_profile_m = state.position;  // no sample before the profile: from now
    return std::nullopt;
  }
  const double shift = state.position - *belt->travel_at_profile_m;
  const double step = kStepFraction * belt->geometry.length_m;
  plant::PileProfileEvent moved = Moved(*belt->profile, shift, belt->geometry.length_m);
  moved.time = state.time;
  if (moved.cells_kg.empty()) {
    belt->profile.reset();
    return Empty(belt->geometry.name, state.time);
  }
  if (std::abs(shift - belt->published_shift_m) < step) return std::nullopt;
  belt->published_shift_m = shift;
  return moved;
}

}  // namespace sampleline::messaging
