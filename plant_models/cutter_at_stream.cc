#include "plant_models/cutter_at_stream.h"

#include <numbers>

#include "plant_models/cutter_pass.h"
#include "plant_models/number_text.h"
#include "plant_models/vezin_geometry.h"

namespace sampleline::plant {
namespace {

std::string Mm(double m) { return Fixed(m * 1000.0, 1) + " mm"; }
std::string CmPerS(double m_per_s) { return Fixed(m_per_s * 100.0, 1) + " cm/s"; }

std::string Where(const VezinConfig& v, StreamRadius at, double radius_m) {
  switch (at) {
    case StreamRadius::kInner:
      return "the stream's inner edge";
    case StreamRadius::kCentre:
      return "the stream's centre";
    case StreamRadius::kOuter:
      return "the stream's outer edge";
    case StreamRadius::kRadius:
      break;
  }
  return "r = " + Mm(StreamRadiusM(v, at, radius_m));
}

}  // namespace

std::string CutterAtStream::InnerText() const {
  return rotary ? "at the stream's inner edge (r = " + Mm(inner_radius_m) + ")"
                : "across the whole stream";
}

std::string CutterAtStream::OuterText() const {
  return rotary ? "at the stream's outer edge (r = " + Mm(outer_radius_m) + ")"
                : "across the whole stream";
}

CutterAtStream PrimaryAtStream(const PrimaryCutterConfig& primary) {
  CutterAtStream c;
  c.name = "primary";
  c.opening_inner_m = c.opening_outer_m = primary.aperture_m;
  c.speed_inner_m_per_s = c.speed_outer_m_per_s = primary.speed_m_per_s;
  return c;
}

CutterAtStream VezinAtStream(const VezinConfig& vezin) {
  CutterAtStream c;
  c.name = "vezin";
  c.rotary = true;
  c.inner_radius_m = vezin.cutting_radius_m;
  c.outer_radius_m = StreamOuterRadiusM(vezin);
  c.opening_inner_m = VezinOpeningAtM(vezin, c.inner_radius_m);
  c.opening_outer_m = VezinOpeningAtM(vezin, c.outer_radius_m);
  c.speed_inner_m_per_s = VezinSpeedAtMPerS(vezin, c.inner_radius_m);
  c.speed_outer_m_per_s = VezinSpeedAtMPerS(vezin, c.outer_radius_m);
  c.aperture_radius_m = ApertureRadiusM(vezin);
  c.speed_radius_m = CutterSpeedRadiusM(vezin);
  c.rotor_rad_per_s = vezin.cutter_speed_m_per_s / c.speed_radius_m;
  c.sector_rad = SectorAngleRad(vezin.aperture_m, c.aperture_radius_m);
  return c;
}

std::string VezinCapacityText(const VezinConfig& vezin) {
  const double centre_m = StreamRadiusM(vezin, StreamRadius::kCentre, 0.0);
  return "(the sector between r = " + Mm(vezin.cutting_radius_m) + " and " +
         Mm(StreamOuterRadiusM(vezin)) + ": opening " + Mm(VezinOpeningAtM(vezin, centre_m)) +
         " at the centre x blade " + Mm(vezin.blade_height_m) + " x stream depth " +
         Mm(vezin.stream_depth_m) + ")";
}

std::vector<std::string> CutterAtStreamLines(const LineConfig& line) {
  const CutterAtStream p = PrimaryAtStream(line.primary);
  const CutterAtStream v = VezinAtStream(line.vezin);
  const VezinConfig& vc = line.vezin;
  const double to_deg = 180.0 / std::numbers::pi;
  return {"primary cutter (linear): opening " + Mm(p.opening_inner_m) + " and speed " +
              CmPerS(p.speed_inner_m_per_s) + " at both edges of the stream",
          "vezin cutter: aperture " + Mm(vc.aperture_m) + " stated at " +
              Where(vc, vc.aperture_at, vc.aperture_radius_m) + ", speed " +
              CmPerS(vc.cutter_speed_m_per_s) + " at " +
              Where(vc, vc.cutter_speed_at, vc.cutter_speed_radius_m),
          "  at the stream's inner edge (r = " + Mm(v.inner_radius_m) + "): opening " +
              Mm(v.opening_inner_m) + ", speed " + CmPerS(v.speed_inner_m_per_s),
          "  at the stream's outer edge (r = " + Mm(v.outer_radius_m) + "): opening " +
              Mm(v.opening_outer_m) + ", speed " + CmPerS(v.speed_outer_m_per_s),
          "  rotor " + Fixed(v.rotor_rad_per_s, 3) + " rad/s (" +
              Fixed(v.rotor_rad_per_s / (2.0 * std::numbers::pi), 3) + " turns/s), sector " +
              Fixed(v.sector_rad * to_deg, 2) + " deg (" +
              Fixed(100.0 * v.sector_rad / (2.0 * std::numbers::pi), 2) + " % of a turn)"};
}

}  // namespace sampleline::plant
