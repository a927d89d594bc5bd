#include "plant_models/failure_rate.h"

#include <boost/math/special_functions/beta.hpp>
#include <stdexcept>
#include <string>

namespace sampleline::plant {

FailureRate FailureRateOf(int failed, int checked, double confidence) {
  if (failed < 0 || checked < 0 || failed > checked)
    throw std::invalid_argument("failure rate: " + std::to_string(failed) + " failed of " +
                                std::to_string(checked) + " checked (0 <= failed <= checked)");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("failure rate: confidence must be in (0, 1)");
  FailureRate r;
  r.failed = failed;
  r.checked = checked;
  r.confidence = confidence;
  if (checked == 0) return r;
  const double alpha = 1.0 - confidence;
  const double k = failed, n = checked;
  r.lower = failed == 0 ? 0.0 : boost::math::ibeta_inv(k, n - k + 1.0, alpha / 2.0);
  r.upper = failed == checked ? 1.0 : boost::math::ibeta_inv(k + 1.0, n - k, 1.0 - alpha / 2.0);
  return r;
}

}  // namespace sampleline::plant
