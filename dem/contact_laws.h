#pragma once

// The contact laws of the stage, by the configuration's choice.

#include <memory>

#include "dem/contact_law.h"
#include "dem/dem_config.h"

namespace sampleline::dem {

/// The law `config.contact_law` names, with the configuration's material and knobs.
std::unique_ptr<const ContactLaw> MakeContactLaw(const DemConfig& config);

}  // namespace sampleline::dem
