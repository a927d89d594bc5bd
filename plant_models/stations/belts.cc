#include "plant_models/stations/belts.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plant_models/extraction.h"
#include "plant_models/per_class.h"
#include "plant_models/pile/pile_body_front.h"
#include "plant_models/pile/pile_shape.h"
#include "plant_models/stations/cycle_book.h"

namespace sampleline::plant {

using kernel::SimTime;

Belts::Belts(const LineConfig& config, kernel::Simulator& simulator, CycleBook& book,
             VezinFeed& feed)
    : config_(config),
      sim_(simulator),
      book_(book),
      feed_(feed),
      classes_(config.material.classes.size()),
      segregate_(config.belts.segregation.enabled) {
  for (const BeltConfig* b : {&config.belts.belt_1, &config.belts.belt_2}) {
    if (!(b->speed_m_per_s > 0.0 && b->length_m >= 0.0 && b->width_m > 0.0)) {
      throw std::logic_error("belts: " + b->name + " needs speed > 0, length >= 0, width > 0");
    }
  }
  if (!(config.belts.transfer_time_s >= 0.0 && config.belts.segregation.grid_cells > 0 &&
        config.pile_profile_cells > 0)) {
    throw std::logic_error(
        "belts: transfer_time must be >= 0, segregation.grid_cells and pile_profile_cells > 0");
  }
  const double phi = config.belts.segregation.pile_overdispersion;
  if (!(phi >= 0.0 && std::isfinite(phi))) {
    throw std::logic_error("belts: segregation.pile_overdispersion must be >= 0");
  }
  particle_mass_kg_ = ClassParticleMasses(config.material);
  if (segregate_) {
    belt_shear_rate_per_s_ =
        PileSegregation::ResolveParameters(config.belts.segregation, config.material)
            .belt_shear_rate_1_per_s;
  }
  ev_belt1_arrival_ = sim_.RegisterEventType("sample_belt_1.burden_at_head");
  ev_landing_ = sim_.RegisterEventType("sample_belt_2.burden_landed");
  ev_belt2_arrival_ = sim_.RegisterEventType("sample_belt_2.burden_at_head");
  ev_column_end_ = sim_.RegisterEventType("sample_belt_2.column_discharged");
}

int Belts::Index(const std::string& name) const {
  if (name == config_.belts.belt_1.name) return 1;
  if (name == config_.belts.belt_2.name) return 2;
  throw std::invalid_argument("must be '" + config_.belts.belt_1.name + "' or '" +
                              config_.belts.belt_2.name + "', got '" + name + "'");
}

const BeltConfig& Belts::Belt(int belt) const {
  return belt == 1 ? config_.belts.belt_1 : config_.belts.belt_2;
}

double Belts::Speed(int belt) const { return state(belt).running ? Belt(belt).speed_m_per_s : 0.0; }

void Belts::Start() {
  for (BeltState& b : belts_) b.since = sim_.now();
}

void Belts::Lay(int cycle, const PerClass& kg) {
  if (Sum(kg) <= 0.0) {  // nothing was cut (both feeders off): no burden
    book_.MarkBurdenGone(cycle);
    book_.TryComplete(cycle);
    return;
  }
  const BeltConfig& b1 = config_.belts.belt_1;
  const BurdenShape shape =
      ShapeBurden(Sum(kg) / config_.material.bulk_density_kg_per_m3,
                  config_.material.repose_angle_rad, Speed(1), config_.primary.discharge_duration_s,
                  b1.width_m, config_.belts.segregation.grid_cells);
  auto pile = std::make_unique<Pile>();
  pile->id = next_pile_id_++;
  pile->cycle = cycle;
  pile->stage = PileStage::kBelt1;
  pile->field = std::make_unique<PileField>(config_, segregate_, trips_);
  pile->field->Lay(shape.length_m, b1.width_m, DistributeColumns(shape, kg),
                   config_.primary.discharge_duration_s);
  pile->total_kg = kg;
  pile->remaining_m = std::max(0.0, b1.length_m - shape.front_offset_m);
  pile->updated = sim_.now();
  pile->discharged_kg = Zeros(classes_);
  Pile& p = *pile;
  piles_[p.id] = std::move(pile);
  ScheduleArrival(p);
  PublishProfile(p);
}

void Belts::UpdatePosition(Pile& pile) {
  const int belt = pile.belt();
  const double dt = (sim_.now() - pile.updated).seconds();
  if (state(belt).running) {
    pile.remaining_m = std::max(0.0, pile.remaining_m - Speed(belt) * dt);
    pile.unevolved_s += dt;
  }
  pile.updated = sim_.now();
}

void Belts::ScheduleArrival(Pile& pile) {
  const int belt = pile.belt();
  if (!state(belt).running) return;
  const SimTime at = sim_.now() + SimTime::FromSecondsRounded(pile.remaining_m / Speed(belt));
  const int id = pile.id;
  if (belt == 1) {
    pile.event = sim_.Schedule(at, ev_belt1_arrival_, [this, id] { OnBelt1Arrival(id); });
  } else {
    pile.event = sim_.Schedule(at, ev_belt2_arrival_, [this, id] { OnBelt2Arrival(id); });
  }
}

void Belts::OnBelt1Arrival(int pile_id) {
  Pile& p = *piles_.at(pile_id);
  UpdatePosition(p);
  PublishProfile(p);
  p.field->Evolve(p.unevolved_s, belt_shear_rate_per_s_);
  p.unevolved_s = 0.0;
  // Belt 2 runs stretch times faster and draws the burden out; onto a stopped belt 2 the
  // burden lands in place (no stretch).
  const double stretch = Speed(2) > 0.0 ? Speed(2) / Speed(1) : 1.0;
  p.landing_advance_m = p.field->Transfer(stretch, config_.belts.transfer_time_s);
  p.stage = PileStage::kTransfer;
  p.event = sim_.ScheduleAfter(SimTime::FromSecondsRounded(config_.belts.transfer_time_s),
                               ev_landing_, [this, pile_id] { OnLanding(pile_id); });
}

void Belts::OnLanding(int pile_id) {
  Pile& p = *piles_.at(pile_id);
  p.stage = PileStage::kBelt2;
  // The front lands at belt 2's tail, or ahead of it by what the landing spread threw the
  // first grains forward (segregation_landing.h).
  p.remaining_m = std::max(0.0, config_.belts.belt_2.length_m - p.landing_advance_m);
  p.updated = sim_.now();
  p.unevolved_s = 0.0;
  ScheduleArrival(p);
  PublishProfile(p);
}

void Belts::OnBelt2Arrival(int pile_id) {
  Pile& p = *piles_.at(pile_id);
  UpdatePosition(p);
  p.field->Evolve(p.unevolved_s, belt_shear_rate_per_s_);
  p.unevolved_s = 0.0;
  p.remaining_m = 0.0;
  PublishProfile(p);
  p.stage = PileStage::kDischarging;
  SetDischargeColumns(p);
  if (p.columns.empty()) throw std::logic_error("belts: a burden without columns");
  p.column_m = p.field->Length() / static_cast<double>(p.columns.size());
  p.body_front_m = ExpectedBodyFront(p.columns, p.column_m, particle_mass_kg_, kBodyGapM);
  p.next_column = 0;
  StartNextColumn(p);
}

// The pile reaches the head pulley: this cycle's pile as whole particles around the
// model's mean field (pile_realisation.h; its own stream per cycle, so a replicate's seed
// fixes it and another seed draws another pile), read column by column with each column's
// layering for the bed at the pulley. The draw is made here, on the field that discharges,
// because the field's fluctuations are what the vezin sees and what the particle runs'
// discharge bins measure (docs/segregation.md, "Randomness between replicates").
void Belts::SetDischargeColumns(Pile& p) const {
  PileCells cells = p.field->Cells();
  const double phi = config_.belts.segregation.pile_overdispersion;
  if (phi > 0.0) {
    kernel::RandomEngine rng = sim_.random().Stream("belts.pile." + std::to_string(p.cycle));
    cells = RealisePile(cells, particle_mass_kg_, phi, rng);
  }
  p.columns.assign(cells.size(), Zeros(classes_));
  p.layer_share.assign(cells.size(), {});
  for (std::size_t i = 0; i < cells.size(); ++i) {
    for (const PerClass& cell : cells[i]) plant::AddTo(p.columns[i], cell);
    for (const PerClass& cell : cells[i]) {
      PerClass share = Zeros(classes_);
      for (std::size_t j = 0; j < classes_; ++j) {
        share[j] = p.columns[i][j] > 0.0 ? cell[j] / p.columns[i][j] : 0.0;
      }
      p.layer_share[i].push_back(std::move(share));
    }
  }
}

void Belts::StartNextColumn(Pile& p) {
  if (p.next_column < p.columns.size()) {
    p.column_left_kg = p.columns[p.next_column];
    p.column_layer_share = p.layer_share[p.next_column];
    p.column_left_m = p.column_m;
    ++p.next_column;
    OpenColumnSegment(p);
    return;
  }
  // The burden has left the belt.
  const int cycle = p.cycle;
  book_.at(cycle).pile_tail_s = sim_.now().seconds();
  piles_.erase(p.id);
  book_.MarkBurdenGone(cycle);
  if (tail_) tail_(cycle);
  book_.TryComplete(cycle);
}

void Belts::OpenColumnSegment(Pile& p) {
  if (!state(2).running) return;
  const SimTime duration = SimTime::StepFromSeconds(p.column_left_m / Speed(2));
  const double seconds = duration.seconds();
  p.segment_flow = Scaled(p.column_left_kg, 1.0 / seconds);
  p.segment_t0 = sim_.now();
  p.segment_t1 = sim_.now() + duration;
  p.segment_open = true;
  // The bed's layering at the pulley: each layer's share of each class's flow.
  std::vector<PerClass> layers;
  for (const PerClass& share : p.column_layer_share) {
    PerClass flow = Zeros(classes_);
    for (std::size_t j = 0; j < classes_; ++j) flow[j] = p.segment_flow[j] * share[j];
    layers.push_back(std::move(flow));
  }
  feed_.Open(p.id, sim_.now(), p.cycle, p.segment_flow, std::move(layers));
  RecordFeedFlow(p, Sum(p.segment_flow));
  RecordHead(p);
  const int id = p.id;
  p.event = sim_.Schedule(p.segment_t1, ev_column_end_, [this, id] { OnColumnEnd(id); });
}

// The increment's head is its body's front (the grains thrown ahead of it by the landing
// spread are not the head the vezin's timing is made for; what reaches a stopped vezin is
// counted as lost all the same). With a rigid transfer it is the first column's front.
void Belts::RecordHead(const Pile& p) {
  CycleRecord& rec = book_.at(p.cycle);
  if (rec.pile_head_s) return;
  const double segment_end_m = p.column_m * static_cast<double>(p.next_column);
  if (p.body_front_m >= segment_end_m) return;
  const double segment_start_m = segment_end_m - p.column_left_m;
  const double ahead_m = std::max(0.0, p.body_front_m - segment_start_m);
  rec.pile_head_s = sim_.now().seconds() + ahead_m / Speed(2);
}

void Belts::RecordFeedFlow(Pile& p, double total_kg_per_s) {
  CycleRecord& rec = book_.at(p.cycle);
  rec.feed_peak_kg_per_s = std::max(rec.feed_peak_kg_per_s, total_kg_per_s);
  rec.feed_variation_kg_per_s += std::abs(total_kg_per_s - p.last_flow_kg_per_s);
  p.last_flow_kg_per_s = total_kg_per_s;
}

void Belts::OnColumnEnd(int pile_id) {
  Pile& p = *piles_.at(pile_id);
  feed_.Close(p.id, sim_.now());
  const double dt = (sim_.now() - p.segment_t0).seconds();
  for (std::size_t j = 0; j < classes_; ++j) p.discharged_kg[j] += p.segment_flow[j] * dt;
  p.segment_open = false;
  if (p.next_column >= p.columns.size()) RecordFeedFlow(p, 0.0);
  StartNextColumn(p);
}

void Belts::Stop(int belt) {
  if (!state(belt).running) return;
  for (auto& [id, pile] : piles_) {
    Pile& p = *pile;
    const bool on_belt =
        (belt == 1 && p.stage == PileStage::kBelt1) || (belt == 2 && p.stage == PileStage::kBelt2);
    if (on_belt) {
      UpdatePosition(p);
      sim_.Cancel(p.event);
    } else if (belt == 2 && p.stage == PileStage::kDischarging && p.segment_open) {
      feed_.Close(p.id, sim_.now());
      const double dt = (sim_.now() - p.segment_t0).seconds();
      for (std::size_t j = 0; j < classes_; ++j) {
        const double delivered = p.segment_flow[j] * dt;
        p.discharged_kg[j] += delivered;
        p.column_left_kg[j] -= delivered;
      }
      p.column_left_m = Speed(2) * (p.segment_t1 - sim_.now()).seconds();
      p.segment_open = false;
      // A head still ahead in this segment arrives after the restart (RecordHead again).
      CycleRecord& rec = book_.at(p.cycle);
      if (rec.pile_head_s && *rec.pile_head_s > sim_.now().seconds()) rec.pile_head_s.reset();
      sim_.Cancel(p.event);
      RecordFeedFlow(p, 0.0);
    }
  }
  BeltState& b = state(belt);
  b.travel_m += Speed(belt) * (sim_.now() - b.since).seconds();
  b.since = sim_.now();
  b.running = false;
  book_.Alarm("belt_stop", Severity::kAlarm, Belt(belt).name + " stopped", {{"belt", belt}});
}

void Belts::Restart(int belt) {
  BeltState& b = state(belt);
  if (b.running) return;
  b.running = true;
  b.since = sim_.now();
  for (auto& [id, pile] : piles_) {
    Pile& p = *pile;
    const bool on_belt =
        (belt == 1 && p.stage == PileStage::kBelt1) || (belt == 2 && p.stage == PileStage::kBelt2);
    if (on_belt) {
      p.updated = sim_.now();
      ScheduleArrival(p);
    } else if (belt == 2 && p.stage == PileStage::kDischarging && !p.segment_open) {
      OpenColumnSegment(p);
    }
  }
  book_.Alarm("belt_restart", Severity::kInfo, Belt(belt).name + " running again",
              {{"belt", belt}});
}

void Belts::PublishProfile(const Pile& p) const {
  if (!book_.observed()) return;
  const int belt = p.belt();
  const std::vector<PerClass> columns = p.field->Columns();
  const std::size_t cells =
      std::min<std::size_t>(static_cast<std::size_t>(config_.pile_profile_cells), columns.size());
  PileProfileEvent e;
  e.time = sim_.now();
  e.belt = Belt(belt).name;
  const double length = p.field->Length();
  e.cell_length_m = length / static_cast<double>(cells);
  e.first_cell_m = Belt(belt).length_m - p.remaining_m - length;
  e.cells_kg.assign(cells, Zeros(classes_));
  // Cells from the burden's tail (back) to its front; columns are front first.
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::size_t from_back = columns.size() - 1 - i;
    const std::size_t cell = from_back * cells / columns.size();
    plant::AddTo(e.cells_kg[cell], columns[i]);
  }
  book_.Notify([&](LineObserver& o) { o.OnPileProfile(e); });
}

void Belts::AddTo(MassBalance& b) const {
  for (const auto& [id, pile] : piles_) {
    const Pile& p = *pile;
    switch (p.stage) {
      case PileStage::kBelt1:
        plant::AddTo(b.belt_1_kg, p.total_kg);
        break;
      case PileStage::kTransfer:
        plant::AddTo(b.in_flight_kg, p.total_kg);
        break;
      case PileStage::kBelt2:
        plant::AddTo(b.belt_2_kg, p.total_kg);
        break;
      case PileStage::kDischarging: {
        const double open_s = p.segment_open ? (sim_.now() - p.segment_t0).seconds() : 0.0;
        for (std::size_t j = 0; j < classes_; ++j) {
          b.belt_2_kg[j] += p.total_kg[j] - p.discharged_kg[j] -
                            (p.segment_open ? p.segment_flow[j] * open_s : 0.0);
        }
        break;
      }
    }
  }
}

void Belts::PublishStates() const {
  for (int belt = 1; belt <= 2; ++belt) {
    StationStateEvent e;
    e.time = sim_.now();
    e.station = Belt(belt).name;
    const BeltState& b = state(belt);
    // Distance the belt surface has travelled since the start (m).
    e.position = b.travel_m + Speed(belt) * (sim_.now() - b.since).seconds();
    e.speed = Speed(belt);
    e.mode = b.running ? StationMode::kRunning : StationMode::kFault;
    book_.Notify([&](LineObserver& o) { o.OnStationState(e); });
  }
}

}  // namespace sampleline::plant
