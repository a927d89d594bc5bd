#include "dem/rest_angle.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace sampleline::dem {

double RestAngleRad(double coefficient, double boost) {
  if (!(coefficient >= 0.0) || !(boost >= 0.0)) {
    throw std::invalid_argument("rest angle: coefficient and boost must be >= 0, got " +
                                std::to_string(coefficient) + " and " + std::to_string(boost));
  }
  const double s = coefficient * boost / std::sqrt(1.0 + coefficient * coefficient);
  if (s >= 1.0) return std::numbers::pi;
  return std::atan(coefficient) + std::asin(s);
}

}  // namespace sampleline::dem
