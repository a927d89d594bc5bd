#pragma once

// Each cutter where it meets the stream (issue 30): its opening and speed at the stream's
// inner and outer edges, and for the vezin the rotor speed and the sector angle that follow
// from where the configuration states the aperture and the speed (vezin_geometry.h). The
// sampling rules read the narrowest opening and the fastest point from here; `describe`,
// `run` and the report print it (CutterAtStreamLines).

#include <string>
#include <vector>

#include "plant_models/config.h"

namespace sampleline::plant {

struct CutterAtStream {
  std::string name;     // "primary" or "vezin"
  bool rotary = false;  // the vezin: opening and speed grow with the radius
  /// Rotary: the stream's radial span (m). Linear: 0 (the opening and speed are the same
  /// everywhere across the stream).
  double inner_radius_m = 0.0, outer_radius_m = 0.0;
  double opening_inner_m = 0.0, opening_outer_m = 0.0;
  double speed_inner_m_per_s = 0.0, speed_outer_m_per_s = 0.0;
  /// Rotary: where the aperture and the speed are stated, and what follows from them.
  double aperture_radius_m = 0.0, speed_radius_m = 0.0;
  double rotor_rad_per_s = 0.0;
  double sector_rad = 0.0;

  /// The narrowest opening the stream meets and the fastest point (for a radial sector the
  /// inner and the outer edge; the radii are 0 for the linear cutter).
  double narrowest_opening_m() const { return opening_inner_m; }
  double fastest_speed_m_per_s() const { return speed_outer_m_per_s; }
  /// "at the stream's inner edge (r = 97.1 mm)" for the vezin, "across the whole stream"
  /// for the primary: where a rule was checked, for its message.
  std::string InnerText() const;
  std::string OuterText() const;
};

CutterAtStream PrimaryAtStream(const PrimaryCutterConfig& primary);
/// The sector is NaN unless the aperture is under twice the radius it is stated at.
CutterAtStream VezinAtStream(const VezinConfig& vezin);

/// Where the vezin's overflow volume (VezinCutterCapacityM3) is measured, for the rule's
/// message: "(the sector between r = 97.1 and 137.1 mm: opening 72.4 mm at the centre x blade
/// 50.0 mm x stream depth 40.0 mm)".
std::string VezinCapacityText(const VezinConfig& vezin);

/// The block `describe`, `run` and the report print: one line per figure, for both cutters.
std::vector<std::string> CutterAtStreamLines(const LineConfig& line);

}  // namespace sampleline::plant
