#include "messaging/codec.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sampleline::messaging {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void Fail(const std::string& what) { throw std::logic_error("messaging: " + what); }

std::int8_t ClassCount(std::size_t n, const char* what) {
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int8_t>::max())) {
    Fail(std::string(what) + ": " + std::to_string(n) + " size classes (at most 127 fit)");
  }
  return static_cast<std::int8_t>(n);
}

std::int16_t Count16(std::size_t n, const char* what) {
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int16_t>::max())) {
    Fail(std::string(what) + ": " + std::to_string(n) + " entries (at most 32767 fit)");
  }
  return static_cast<std::int16_t>(n);
}

/// The common length of per-class arrays; an empty array means "not given".
std::size_t CommonLength(std::initializer_list<const plant::PerClass*> arrays, const char* what) {
  std::size_t n = 0;
  for (const plant::PerClass* a : arrays) n = std::max(n, a->size());
  for (const plant::PerClass* a : arrays) {
    if (!a->empty() && a->size() != n) {
      Fail(std::string(what) + ": per-class arrays of lengths " + std::to_string(a->size()) +
           " and " + std::to_string(n));
    }
  }
  return n;
}

/// An absent mass array is zero mass; an absent extraction is undefined (NaN).
std::vector<double> OrFill(const plant::PerClass& a, std::size_t n, double fill) {
  return a.empty() ? std::vector<double>(n, fill) : a;
}

double Sum(const std::vector<double>& a) {
  double s = 0.0;
  for (double v : a) s += v;
  return s;
}

std::vector<lcmt::figure_t> ToFigures(const std::vector<std::pair<std::string, double>>& in) {
  std::vector<lcmt::figure_t> out;
  out.reserve(in.size());
  for (const auto& [name, value] : in) {
    lcmt::figure_t f{};
    f.name = name;
    f.value = value;
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<std::pair<std::string, double>> FromFigures(const std::vector<lcmt::figure_t>& in) {
  std::vector<std::pair<std::string, double>> out;
  out.reserve(in.size());
  for (const auto& f : in) out.emplace_back(f.name, f.value);
  return out;
}

void Expect(bool ok, const char* type, const char* field) {
  if (!ok) Fail(std::string(type) + "." + field + ": count does not match the array length");
}

bool Sized(std::int64_t count, std::size_t length) {
  return count >= 0 && static_cast<std::size_t>(count) == length;
}

void CheckFigures(const std::vector<lcmt::figure_t>& figures, std::int16_t n, const char* type) {
  Expect(Sized(n, figures.size()), type, "n_figures");
}

kernel::SimTime TimeOf(std::int64_t utime) { return kernel::SimTime::FromMicros(utime); }

template <class Enum>
Enum EnumOr(std::int8_t value, std::int8_t max, Enum fallback) {
  return (value >= 0 && value <= max) ? static_cast<Enum>(value) : fallback;
}

}  // namespace

const char* ToString(VezinPhase phase) {
  switch (phase) {
    case VezinPhase::kStart:
      return "start";
    case VezinPhase::kStop:
      return "stop";
    case VezinPhase::kPark:
      return "park";
  }
  return "unknown";
}

const char* ToString(DecodeError error) {
  switch (error) {
    case DecodeError::kNone:
      return "none";
    case DecodeError::kTooShort:
      return "too_short";
    case DecodeError::kFingerprint:
      return "fingerprint";
    case DecodeError::kMalformed:
      return "malformed";
    case DecodeError::kTrailingBytes:
      return "trailing_bytes";
  }
  return "unknown";
}

std::int64_t Fingerprint(std::span<const std::uint8_t> data) {
  if (data.size() < 8) return 0;
  std::uint64_t hash = 0;
  for (int i = 0; i < 8; ++i) hash = (hash << 8) | data[static_cast<std::size_t>(i)];
  return static_cast<std::int64_t>(hash);
}

// ---- Event -> message ------------------------------------------------------------------

lcmt::primary_cut_t ToMessage(const plant::PrimaryCutEvent& e) {
  lcmt::primary_cut_t m{};
  m.utime = e.time.micros();
  m.cycle = e.cycle;
  m.direction = static_cast<std::int8_t>(e.direction >= 0 ? 1 : -1);
  m.start_s = e.start_s;
  m.enter_s = e.enter_s;
  m.leave_s = e.leave_s;
  m.end_s = e.end_s;
  m.speed_enter_m_per_s = e.speed_enter_m_per_s;
  m.speed_leave_m_per_s = e.speed_leave_m_per_s;
  m.constant_speed = e.constant_speed ? 1 : 0;
  m.stalled = e.stalled ? 1 : 0;
  m.n_classes = ClassCount(e.increment_kg.size(), "primary cut");
  m.increment_kg = e.increment_kg;
  m.increment_total_kg = Sum(m.increment_kg);
  return m;
}

lcmt::vezin_cut_t ToVezinCutMessage(const plant::VezinIncrementEvent& e) {
  lcmt::vezin_cut_t m{};
  m.utime = e.time.micros();
  m.cycle = e.cycle;
  m.index = e.index;
  m.enter_s = e.enter_s;
  m.leave_s = e.leave_s;
  m.speed_m_per_s = e.speed_m_per_s;
  return m;
}

lcmt::increment_result_t ToIncrementMessage(const plant::VezinIncrementEvent& e) {
  const std::size_t n =
      CommonLength({&e.fed_kg, &e.sample_kg, &e.reject_kg, &e.extraction_pct}, "vezin increment");
  lcmt::increment_result_t m{};
  m.utime = e.time.micros();
  m.cycle = e.cycle;
  m.index = e.index;
  m.n_classes = ClassCount(n, "vezin increment");
  m.fed_kg = OrFill(e.fed_kg, n, 0.0);
  m.sample_kg = OrFill(e.sample_kg, n, 0.0);
  m.reject_kg = OrFill(e.reject_kg, n, 0.0);
  m.extraction_pct = OrFill(e.extraction_pct, n, kNaN);
  m.has_extraction = e.has_extraction ? 1 : 0;
  m.sample_total_kg = Sum(m.sample_kg);
  return m;
}

lcmt::vezin_phase_t ToVezinPhaseMessage(kernel::SimTime time, int cycle, VezinPhase phase,
                                        double park_angle_rad) {
  lcmt::vezin_phase_t m{};
  m.utime = time.micros();
  m.cycle = cycle;
  m.phase = static_cast<std::int8_t>(phase);
  m.phase_name = ToString(phase);
  m.park_angle_rad = phase == VezinPhase::kPark ? park_angle_rad : 0.0;
  return m;
}

lcmt::cycle_summary_t ToMessage(const plant::CycleSummaryEvent& e) {
  const std::size_t n = CommonLength(
      {&e.lot_kg, &e.sample_kg, &e.reject_kg, &e.lost_kg, &e.extraction_pct}, "cycle summary");
  lcmt::cycle_summary_t m{};
  m.utime = e.time.micros();
  m.cycle = e.cycle;
  m.primary_cut_s = e.primary_cut_s;
  m.vezin_start_s = e.vezin_start_s;
  m.vezin_stop_s = e.vezin_stop_s;
  m.vezin_park_s = e.vezin_park_s;
  m.park_angle_rad = e.park_angle_rad;
  m.pile_head_s = e.pile_head_s;
  m.pile_tail_s = e.pile_tail_s;
  m.increments = e.increments;
  m.n_classes = ClassCount(n, "cycle summary");
  m.lot_kg = OrFill(e.lot_kg, n, 0.0);
  m.sample_kg = OrFill(e.sample_kg, n, 0.0);
  m.reject_kg = OrFill(e.reject_kg, n, 0.0);
  m.lost_kg = OrFill(e.lost_kg, n, 0.0);
  m.extraction_pct = OrFill(e.extraction_pct, n, kNaN);
  m.has_extraction = e.has_extraction ? 1 : 0;
  m.sample_total_kg = Sum(m.sample_kg);
  m.n_checks = Count16(e.checks.size(), "cycle summary checks");
  m.checks.reserve(e.checks.size());
  for (const plant::CheckResult& c : e.checks) {
    lcmt::check_result_t r{};
    r.rule = c.rule;
    r.verdict = static_cast<std::int8_t>(c.verdict);
    r.verdict_name = plant::ToString(c.verdict);
    r.text = c.text;
    r.cycle = c.cycle;
    r.n_figures = Count16(c.figures.size(), "check figures");
    r.figures = ToFigures(c.figures);
    m.checks.push_back(std::move(r));
  }
  return m;
}

lcmt::station_state_t ToMessage(const plant::StationStateEvent& e) {
  lcmt::station_state_t m{};
  m.utime = e.time.micros();
  m.station = e.station;
  m.position = e.position;
  m.speed = e.speed;
  m.mode = static_cast<std::int8_t>(e.mode);
  m.mode_name = plant::ToString(e.mode);
  return m;
}

lcmt::pile_profile_t ToMessage(const plant::PileProfileEvent& e, int max_cells) {
  if (max_cells < 1) {
    throw std::invalid_argument("pile profile: max_cells must be >= 1, got " +
                                std::to_string(max_cells));
  }
  const std::size_t model_cells = e.cells_kg.size();
  const std::size_t classes = model_cells == 0 ? 0 : e.cells_kg.front().size();
  for (const plant::PerClass& cell : e.cells_kg) {
    if (cell.size() != classes) {
      Fail("pile profile of " + e.belt + ": cells with " + std::to_string(cell.size()) + " and " +
           std::to_string(classes) + " classes");
    }
  }
  const std::size_t limit = static_cast<std::size_t>(max_cells);
  const std::size_t merged = model_cells <= limit ? 1 : (model_cells + limit - 1) / limit;
  const std::size_t out_cells = (model_cells + merged - 1) / merged;

  lcmt::pile_profile_t m{};
  m.utime = e.time.micros();
  m.belt = e.belt;
  m.first_cell_m = e.first_cell_m;
  m.cell_length_m = e.cell_length_m * static_cast<double>(merged);
  m.model_cells = Count16(model_cells, "pile profile cells");
  m.cells_merged = static_cast<std::int16_t>(merged);
  m.n_cells = Count16(out_cells, "pile profile cells");
  m.n_classes = ClassCount(classes, "pile profile");
  m.cells_kg.assign(out_cells, std::vector<double>(classes, 0.0));
  m.total_kg = 0.0;
  for (std::size_t i = 0; i < model_cells; ++i) {
    for (std::size_t k = 0; k < classes; ++k) {
      m.cells_kg[i / merged][k] += e.cells_kg[i][k];
      m.total_kg += e.cells_kg[i][k];
    }
  }
  return m;
}

lcmt::alarm_t ToMessage(const plant::AlarmEvent& e) {
  lcmt::alarm_t m{};
  m.utime = e.time.micros();
  m.rule = e.rule;
  m.severity = static_cast<std::int8_t>(e.severity);
  m.severity_name = plant::ToString(e.severity);
  m.text = e.text;
  m.n_figures = Count16(e.figures.size(), "alarm figures");
  m.figures = ToFigures(e.figures);
  return m;
}

// ---- Message -> event ------------------------------------------------------------------

plant::PrimaryCutEvent ToEvent(const lcmt::primary_cut_t& m) {
  plant::PrimaryCutEvent e;
  e.time = TimeOf(m.utime);
  e.cycle = m.cycle;
  e.direction = m.direction < 0 ? -1 : +1;  // an int8 on the wire: +1 or -1
  e.start_s = m.start_s;
  e.enter_s = m.enter_s;
  e.leave_s = m.leave_s;
  e.end_s = m.end_s;
  e.speed_enter_m_per_s = m.speed_enter_m_per_s;
  e.speed_leave_m_per_s = m.speed_leave_m_per_s;
  e.constant_speed = m.constant_speed != 0;
  e.stalled = m.stalled != 0;
  e.increment_kg = m.increment_kg;
  return e;
}

plant::VezinIncrementEvent ToEvent(const lcmt::vezin_cut_t& cut,
                                   const lcmt::increment_result_t* result) {
  plant::VezinIncrementEvent e;
  e.time = TimeOf(cut.utime);
  e.cycle = cut.cycle;
  e.index = cut.index;
  e.enter_s = cut.enter_s;
  e.leave_s = cut.leave_s;
  e.speed_m_per_s = cut.speed_m_per_s;
  if (result != nullptr) {
    e.fed_kg = result->fed_kg;
    e.sample_kg = result->sample_kg;
    e.reject_kg = result->reject_kg;
    e.extraction_pct = result->extraction_pct;
    e.has_extraction = result->has_extraction != 0;
  }
  return e;
}

plant::CycleSummaryEvent ToEvent(const lcmt::cycle_summary_t& m) {
  plant::CycleSummaryEvent e;
  e.time = TimeOf(m.utime);
  e.cycle = m.cycle;
  e.primary_cut_s = m.primary_cut_s;
  e.vezin_start_s = m.vezin_start_s;
  e.vezin_stop_s = m.vezin_stop_s;
  e.vezin_park_s = m.vezin_park_s;
  e.park_angle_rad = m.park_angle_rad;
  e.pile_head_s = m.pile_head_s;
  e.pile_tail_s = m.pile_tail_s;
  e.increments = m.increments;
  e.lot_kg = m.lot_kg;
  e.sample_kg = m.sample_kg;
  e.reject_kg = m.reject_kg;
  e.lost_kg = m.lost_kg;
  e.extraction_pct = m.extraction_pct;
  e.has_extraction = m.has_extraction != 0;
  for (const lcmt::check_result_t& r : m.checks) {
    plant::CheckResult c;
    c.rule = r.rule;
    c.verdict = EnumOr(r.verdict, lcmt::check_result_t::VERDICT_FAIL, plant::Verdict::kFail);
    c.text = r.text;
    c.cycle = r.cycle;
    c.figures = FromFigures(r.figures);
    e.checks.push_back(std::move(c));
  }
  return e;
}

plant::StationStateEvent ToEvent(const lcmt::station_state_t& m) {
  plant::StationStateEvent e;
  e.time = TimeOf(m.utime);
  e.station = m.station;
  e.position = m.position;
  e.speed = m.speed;
  e.mode = EnumOr(m.mode, lcmt::station_state_t::MODE_FAULT, plant::StationMode::kFault);
  return e;
}

plant::PileProfileEvent ToEvent(const lcmt::pile_profile_t& m) {
  plant::PileProfileEvent e;
  e.time = TimeOf(m.utime);
  e.belt = m.belt;
  e.first_cell_m = m.first_cell_m;
  e.cell_length_m = m.cell_length_m;
  e.cells_kg = m.cells_kg;
  return e;
}

plant::AlarmEvent ToEvent(const lcmt::alarm_t& m) {
  plant::AlarmEvent e;
  e.time = TimeOf(m.utime);
  e.rule = m.rule;
  e.severity = EnumOr(m.severity, lcmt::alarm_t::SEVERITY_CRITICAL, plant::Severity::kCritical);
  e.text = m.text;
  e.figures = FromFigures(m.figures);
  return e;
}

// ---- Count checks ----------------------------------------------------------------------

void CheckCounts(const lcmt::primary_cut_t& m) {
  Expect(Sized(m.n_classes, m.increment_kg.size()), "primary_cut_t", "n_classes");
}

void CheckCounts(const lcmt::vezin_cut_t&) {}

void CheckCounts(const lcmt::increment_result_t& m) {
  for (const auto* a : {&m.fed_kg, &m.sample_kg, &m.reject_kg, &m.extraction_pct}) {
    Expect(Sized(m.n_classes, a->size()), "increment_result_t", "n_classes");
  }
}

void CheckCounts(const lcmt::vezin_phase_t&) {}

void CheckCounts(const lcmt::cycle_summary_t& m) {
  for (const auto* a : {&m.lot_kg, &m.sample_kg, &m.reject_kg, &m.lost_kg, &m.extraction_pct}) {
    Expect(Sized(m.n_classes, a->size()), "cycle_summary_t", "n_classes");
  }
  Expect(Sized(m.n_checks, m.checks.size()), "cycle_summary_t", "n_checks");
  for (const auto& c : m.checks) CheckFigures(c.figures, c.n_figures, "check_result_t");
}

void CheckCounts(const lcmt::station_state_t&) {}

void CheckCounts(const lcmt::pile_profile_t& m) {
  Expect(Sized(m.n_cells, m.cells_kg.size()), "pile_profile_t", "n_cells");
  for (const auto& cell : m.cells_kg) {
    Expect(Sized(m.n_classes, cell.size()), "pile_profile_t", "n_classes");
  }
}

void CheckCounts(const lcmt::alarm_t& m) { CheckFigures(m.figures, m.n_figures, "alarm_t"); }

void CheckCounts(const lcmt::twin_status_t& m) {
  Expect(Sized(m.n_classes, m.class_size_mm.size()), "twin_status_t", "n_classes");
  Expect(Sized(m.n_belts, m.belt_name.size()), "twin_status_t", "n_belts");
  Expect(Sized(m.n_belts, m.belt_length_m.size()), "twin_status_t", "n_belts");
}

}  // namespace sampleline::messaging
