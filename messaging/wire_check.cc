#include "messaging/wire_check.h"

#include "messaging/lcm_types.h"

namespace sampleline::messaging {
namespace {

/// A read position in the bytes; the first failure stops every later read.
class Cursor {
 public:
  explicit Cursor(std::span<const std::uint8_t> data) : data_(data) {}

  bool ok() const { return problem_.empty(); }
  std::size_t position() const { return position_; }
  const std::string& problem() const { return problem_; }

  /// Fixed-size fields (int64, double, ...): `n` bytes.
  void Skip(std::size_t n, const char* field) {
    if (!ok()) return;
    if (n > Left())
      return Fail(field,
                  "needs " + std::to_string(n) + " bytes, " + std::to_string(Left()) + " left");
    position_ += n;
  }
  /// A count field (int8/int16/int32, big-endian, signed); 0 after a failure.
  std::int64_t Count(std::size_t width, const char* field) {
    if (!ok()) return 0;
    if (width > Left()) {
      Fail(field, "needs " + std::to_string(width) + " bytes, " + std::to_string(Left()) + " left");
      return 0;
    }
    std::uint32_t u = 0;
    for (std::size_t i = 0; i < width; ++i) u = (u << 8) | data_[position_ + i];
    position_ += width;
    const int shift = static_cast<int>(32 - 8 * width);
    const auto value = static_cast<std::int64_t>(static_cast<std::int32_t>(u << shift) >> shift);
    if (value < 0) Fail(field, "count " + std::to_string(value) + " is negative");
    return value;
  }
  /// An LCM string: int32 length (NUL included), then the bytes.
  void String(const char* field) {
    if (!ok()) return;
    if (Left() < 4)
      return Fail(field, "string length needs 4 bytes, " + std::to_string(Left()) + " left");
    std::uint32_t u = 0;
    for (std::size_t i = 0; i < 4; ++i) u = (u << 8) | data_[position_ + i];
    position_ += 4;
    const auto length = static_cast<std::int64_t>(static_cast<std::int32_t>(u));
    if (length < 1 || static_cast<std::uint64_t>(length) > Left()) {
      return Fail(field, "string length " + std::to_string(length) + " (allowed 1 to " +
                             std::to_string(Left()) + ", the bytes left)");
    }
    position_ += static_cast<std::size_t>(length);
  }
  /// `count` elements of at least `min_bytes` each must fit in what is left.
  bool Fits(std::int64_t count, std::size_t min_bytes, const char* field) {
    if (!ok()) return false;
    if (static_cast<std::uint64_t>(count) * min_bytes > Left()) {
      Fail(field, std::to_string(count) + " elements need at least " +
                      std::to_string(static_cast<std::uint64_t>(count) * min_bytes) + " bytes, " +
                      std::to_string(Left()) + " left");
      return false;
    }
    return true;
  }
  void Doubles(std::int64_t count, const char* field) {
    if (Fits(count, 8, field)) position_ += static_cast<std::size_t>(count) * 8;
  }

 private:
  std::size_t Left() const { return data_.size() - position_; }
  void Fail(const char* field, const std::string& what) {
    problem_ = std::string(field) + ": " + what + " (at byte " + std::to_string(position_) + ")";
  }

  std::span<const std::uint8_t> data_;
  std::size_t position_ = 0;
  std::string problem_;
};

constexpr std::size_t kI8 = 1, kI16 = 2, kI32 = 4, kI64 = 8, kF64 = 8, kBool = 1;
constexpr std::size_t kMinStringBytes = 5;  // int32 length and the NUL

// figure_t: string name; double value.
void Figures(Cursor& c, std::int64_t n, const char* field) {
  if (!c.Fits(n, kMinStringBytes + kF64, field)) return;
  for (std::int64_t i = 0; i < n && c.ok(); ++i) {
    c.String("figure_t.name");
    c.Skip(kF64, "figure_t.value");
  }
}

template <class Message>
WireCheck Walk(std::span<const std::uint8_t> data, void (*body)(Cursor&)) {
  Cursor c(data);
  c.Skip(8, "fingerprint");
  c.Skip(kI64 * 2, "utime, seq");
  body(c);
  WireCheck out;
  out.ok = c.ok();
  out.bytes = c.position();
  if (!out.ok) out.problem = std::string(Message::getTypeName()) + "." + c.problem();
  return out;
}

}  // namespace

template <>
WireCheck CheckWire<lcmt::primary_cut_t>(std::span<const std::uint8_t> data) {
  return Walk<lcmt::primary_cut_t>(data, [](Cursor& c) {
    c.Skip(kI32 + kI8 + 6 * kF64 + 2 * kBool, "cycle .. stalled");
    const std::int64_t n = c.Count(kI8, "n_classes");
    c.Doubles(n, "increment_kg");
    c.Skip(kF64, "increment_total_kg");
  });
}

template <>
WireCheck CheckWire<lcmt::vezin_phase_t>(std::span<const std::uint8_t> data) {
  return Walk<lcmt::vezin_phase_t>(data, [](Cursor& c) {
    c.Skip(kI32 + kI8, "cycle, phase");
    c.String("phase_name");
    c.Skip(kF64, "park_angle_rad");
  });
}

template <>
WireCheck CheckWire<lcmt::vezin_cut_t>(std::span<const std::uint8_t> data) {
  return Walk<lcmt::vezin_cut_t>(
      data, [](Cursor& c) { c.Skip(2 * kI32 + 3 * kF64, "cycle .. speed_m_per_s"); });
}

template <>
WireCheck CheckWire<lcmt::increment_result_t>(std::span<const std::uint8_t> data) {
  return Walk<lcmt::increment_result_t>(data, [](Cursor& c) {
    c.Skip(2 * kI32, "cycle, index");
    const std::int64_t n = c.Count(kI8, "n_classes");
    c.Doubles(n, "fed_kg");
    c.Doubles(n, "sample_kg");
    c.Doubles(n, "reject_kg");
    c.Doubles(n, "extraction_pct");
    c.Skip(kBool + kF64, "has_extraction, sample_total_kg");
  });
}

template <>
WireCheck CheckWire<lcmt::cycle_summary_t>(std::span<const std::uint8_t> data) {
  return Walk<lcmt::cycle_summary_t>(data, [](Cursor& c) {
    c.Skip(kI32 + 7 * kF64 + kI32, "cycle .. increments");
    const std::int64_t n = c.Count(kI8, "n_classes");
    for (const char* field : {"lot_kg", "sample_kg", "reject_kg", "lost_kg", "extraction_pct"}) {
      c.Doubles(n, field);
    }
    c.Skip(kBool + kF64, "has_extraction, sample_total_kg");
    const std::int64_t checks = c.Count(kI16, "n_checks");
    // check_result_t: string rule; int8 verdict; string verdict_name; string text;
    // int32 cycle; int16 n_figures; figure_t figures[n_figures].
    if (!c.Fits(checks, 3 * kMinStringBytes + kI8 + kI32 + kI16, "checks")) return;
    for (std::int64_t i = 0; i < checks && c.ok(); ++i) {
      c.String("check_result_t.rule");
      c.Skip(kI8, "check_result_t.verdict");
      c.String("check_result_t.verdict_name");
      c.String("check_result_t.text");
      c.Skip(kI32, "check_result_t.cycle");
      const std::int64_t figures = c.Count(kI16, "check_result_t.n_figures");
      Figures(c, figures, "check_result_t.figures");
    }
  });
}

template <>
WireCheck CheckWire<lcmt::station_state_t>(std::span<const std::uint8_t> data) {
  return Walk<lcmt::station_state_t>(data, [](Cursor& c) {
    c.String("station");
    c.Skip(2 * kF64 + kI8, "position, speed, mode");
    c.String("mode_name");
  });
}

template <>
WireCheck CheckWire<lcmt::pile_profile_t>(std::span<const std::uint8_t> data) {
  return Walk<lcmt::pile_profile_t>(data, [](Cursor& c) {
    c.String("belt");
    c.Skip(2 * kF64, "first_cell_m, cell_length_m");
    c.Skip(2 * kI16, "model_cells, cells_merged");
    const std::int64_t cells = c.Count(kI16, "n_cells");
    const std::int64_t classes = c.Count(kI8, "n_classes");
    c.Doubles(cells * classes, "cells_kg");
    c.Skip(kF64, "total_kg");
  });
}

template <>
WireCheck CheckWire<lcmt::alarm_t>(std::span<const std::uint8_t> data) {
  return Walk<lcmt::alarm_t>(data, [](Cursor& c) {
    c.String("rule");
    c.Skip(kI8, "severity");
    c.String("severity_name");
    c.String("text");
    const std::int64_t n = c.Count(kI16, "n_figures");
    Figures(c, n, "figures");
  });
}

template <>
WireCheck CheckWire<lcmt::twin_status_t>(std::span<const std::uint8_t> data) {
  return Walk<lcmt::twin_status_t>(data, [](Cursor& c) {
    c.Skip(kI64 + 6 * kF64 + 2 * kI64 + kI8, "wall_utime .. state");
    c.String("state_name");
    c.Skip(2 * kI32, "replicate, replicates");
    c.Doubles(c.Count(kI8, "n_classes"), "class_size_mm");
    const std::int64_t belts = c.Count(kI8, "n_belts");
    for (std::int64_t b = 0; b < belts; ++b) c.String("belt_name");
    c.Doubles(belts, "belt_length_m");
  });
}

}  // namespace sampleline::messaging
