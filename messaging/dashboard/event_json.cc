#include "messaging/dashboard/event_json.h"

#include <variant>
#include <vector>

namespace sampleline::messaging::dashboard {
namespace {

using nlohmann::json;

json Figures(const std::vector<lcmt::figure_t>& figures) {
  json out = json::array();
  for (const lcmt::figure_t& f : figures) out.push_back({{"name", f.name}, {"value", f.value}});
  return out;
}

void Fill(const lcmt::primary_cut_t& m, json* j) {
  json& o = *j;
  o["cycle"] = m.cycle;
  o["direction"] = m.direction;
  o["start_s"] = m.start_s;
  o["enter_s"] = m.enter_s;
  o["leave_s"] = m.leave_s;
  o["end_s"] = m.end_s;
  o["speed_enter_m_per_s"] = m.speed_enter_m_per_s;
  o["speed_leave_m_per_s"] = m.speed_leave_m_per_s;
  o["constant_speed"] = m.constant_speed;
  o["stalled"] = m.stalled;
  o["increment_kg"] = m.increment_kg;
  o["increment_total_kg"] = m.increment_total_kg;
}

void Fill(const lcmt::vezin_phase_t& m, json* j) {
  json& o = *j;
  o["cycle"] = m.cycle;
  o["phase"] = m.phase;
  o["phase_name"] = m.phase_name;
  o["park_angle_rad"] = m.park_angle_rad;
}

void Fill(const lcmt::vezin_cut_t& m, json* j) {
  json& o = *j;
  o["cycle"] = m.cycle;
  o["index"] = m.index;
  o["enter_s"] = m.enter_s;
  o["leave_s"] = m.leave_s;
  o["speed_m_per_s"] = m.speed_m_per_s;
}

void Fill(const lcmt::increment_result_t& m, json* j) {
  json& o = *j;
  o["cycle"] = m.cycle;
  o["index"] = m.index;
  o["fed_kg"] = m.fed_kg;
  o["sample_kg"] = m.sample_kg;
  o["reject_kg"] = m.reject_kg;
  o["extraction_pct"] = m.extraction_pct;
  o["has_extraction"] = m.has_extraction;
  o["sample_total_kg"] = m.sample_total_kg;
}

void Fill(const lcmt::cycle_summary_t& m, json* j) {
  json& o = *j;
  o["cycle"] = m.cycle;
  o["primary_cut_s"] = m.primary_cut_s;
  o["vezin_start_s"] = m.vezin_start_s;
  o["vezin_stop_s"] = m.vezin_stop_s;
  o["vezin_park_s"] = m.vezin_park_s;
  o["park_angle_rad"] = m.park_angle_rad;
  o["pile_head_s"] = m.pile_head_s;
  o["pile_tail_s"] = m.pile_tail_s;
  o["increments"] = m.increments;
  o["lot_kg"] = m.lot_kg;
  o["sample_kg"] = m.sample_kg;
  o["reject_kg"] = m.reject_kg;
  o["lost_kg"] = m.lost_kg;
  o["extraction_pct"] = m.extraction_pct;
  o["has_extraction"] = m.has_extraction;
  o["sample_total_kg"] = m.sample_total_kg;
  json checks = json::array();
  for (const lcmt::check_result_t& c : m.checks) {
    checks.push_back({{"rule", c.rule},
                      {"verdict", c.verdict},
                      {"verdict_name", c.verdict_name},
                      {"text", c.text},
                      {"cycle", c.cycle},
                      {"figures", Figures(c.figures)}});
  }
  o["checks"] = std::move(checks);
}

void Fill(const lcmt::station_state_t& m, json* j) {
  json& o = *j;
  o["station"] = m.station;
  o["position"] = m.position;
  o["speed"] = m.speed;
  o["mode"] = m.mode;
  o["mode_name"] = m.mode_name;
}

void Fill(const lcmt::pile_profile_t& m, json* j) {
  json& o = *j;
  o["belt"] = m.belt;
  o["first_cell_m"] = m.first_cell_m;
  o["cell_length_m"] = m.cell_length_m;
  o["model_cells"] = m.model_cells;
  o["cells_merged"] = m.cells_merged;
  o["n_classes"] = m.n_classes;
  o["cells_kg"] = m.cells_kg;
  std::vector<double> cell_total_kg;
  cell_total_kg.reserve(m.cells_kg.size());
  for (const std::vector<double>& cell : m.cells_kg) {
    double sum_kg = 0.0;
    for (double kg : cell) sum_kg += kg;
    cell_total_kg.push_back(sum_kg);
  }
  o["cell_total_kg"] = std::move(cell_total_kg);
  o["total_kg"] = m.total_kg;
}

void Fill(const lcmt::alarm_t& m, json* j) {
  json& o = *j;
  o["rule"] = m.rule;
  o["severity"] = m.severity;
  o["severity_name"] = m.severity_name;
  o["text"] = m.text;
  o["figures"] = Figures(m.figures);
}

void Fill(const lcmt::twin_status_t& m, json* j) {
  json& o = *j;
  o["wall_utime"] = m.wall_utime;
  o["sim_elapsed_s"] = m.sim_elapsed_s;
  o["wall_elapsed_s"] = m.wall_elapsed_s;
  o["realtime_factor"] = m.realtime_factor;
  o["target_realtime_factor"] = m.target_realtime_factor;
  o["lag_s"] = m.lag_s;
  o["max_lag_s"] = m.max_lag_s;
  o["events_dispatched"] = m.events_dispatched;
  o["messages_published"] = m.messages_published;
  o["state"] = m.state;
  o["state_name"] = m.state_name;
  o["replicate"] = m.replicate;  // 0-based index, as on the wire
  o["replicates"] = m.replicates;
  o["class_size_mm"] = m.class_size_mm;
  json belts = json::array();
  for (std::size_t i = 0; i < m.belt_name.size() && i < m.belt_length_m.size(); ++i) {
    belts.push_back({{"name", m.belt_name[i]}, {"length_m", m.belt_length_m[i]}});
  }
  o["belts"] = std::move(belts);
}

}  // namespace

// The page's event types are the messages' one spelling (messaging/channels.h).
const char* EventType(MessageKind kind) { return ToString(kind); }

nlohmann::json ToJson(const DecodedMessage& message) {
  json out = {{"type", EventType(message.kind)},
              {"channel", message.channel},
              {"utime", message.utime},
              {"seq", message.seq},
              {"t_s", static_cast<double>(message.utime) * 1e-6}};
  std::visit([&out](const auto& m) { Fill(m, &out); }, message.message);
  return out;
}

}  // namespace sampleline::messaging::dashboard
