#include "dem/contact_laws.h"

#include <stdexcept>

#include "dem/hertz_mindlin_contact_law.h"
#include "dem/impulse_contact_law.h"

namespace sampleline::dem {

std::unique_ptr<const ContactLaw> MakeContactLaw(const DemConfig& config) {
  switch (config.contact_law) {
    case ContactLawKind::kImpulse:
      return std::make_unique<ImpulseContactLaw>(config.material, config.knobs);
    case ContactLawKind::kHertzMindlin:
      return std::make_unique<HertzMindlinContactLaw>(config.material, config.knobs);
  }
  throw std::invalid_argument("DemConfig: unknown contact law");
}

}  // namespace sampleline::dem
