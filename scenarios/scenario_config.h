#pragma once

// The Scenario: what a scenario file configures (the line, the pass models, the run),
// and where each key that was given came from.

#include <map>
#include <string>

#include "dem/dem_config.h"
#include "dem/liggghts/liggghts_config.h"
#include "plant_models/config.h"
#include "plant_models/pile/segregation_landing.h"
#include "plant_models/stations/geometric_pass.h"

namespace sampleline::scenarios {

/// Where a value came from: a file position, or a `--set KEY=VALUE` flag (line 0).
struct Location {
  std::string file;
  int line = 0;  // 1-based; 0 when not known
  int column = 0;
};

/// A loaded, validated configuration.
struct Scenario {
  std::string source;       // file it came from ("<string>" for text)
  std::string description;  // free text from the file
  /// The line: LineConfig's defaults, the rigid stream at the transfer. The landing kernel
  /// the particle runs measured (plant::WithMeasuredLanding) is an option, set by its keys,
  /// not the default: the plant takes 8 vezin increments a cycle in its original settings
  /// and the rigid stream gives 8, the kernel 18; it was measured with a material that
  /// drains at 9-22 deg where the ore stands at 67 deg (issue 31), so the plant's
  /// observation is evidence against that material, not for the kernel
  /// (docs/segregation.md, "What is shipped").
  plant::LineConfig line;
  std::string pass_model = "geometric";  // "geometric" or "dem"
  /// Station-state samples and the 1 s twin status: "auto" (on for a live run, off for a
  /// run that is only logged), "on" or "off" (twin/twin.h, StateSamplesOn).
  std::string state_samples = "auto";
  int replicates = 1;
  /// The LIGGGHTS engine's own settings (`dem.liggghts_ranks`, `dem.liggghts_hostfile`);
  /// its `dem` member is not read: twin/dem_factory gives the engine `dem` below.
  dem::liggghts::LiggghtsConfig liggghts;
  /// The particle stage's configuration (`dem:`): the schema binds its keys to the engines'
  /// struct itself, so every default is dem/dem_config.h's. twin/dem_factory adds what the
  /// plant gives (belt 2 throws the stream) and the soft law's time step.
  dem::DemConfig dem;
  /// The geometric pass model's settings (`geometric:`): the edge rebound as measured on
  /// the particle stage unless the scenario says otherwise.
  plant::GeometricPassOptions geometric{.edge_rebound_fraction =
                                            plant::kMeasuredEdgeReboundFraction};
  /// Where each key that was given came from (schema key, or list key such as
  /// "faults[0].time_s"): the cross-field checks blame a key at its own position.
  std::map<std::string, Location> where;
};

}  // namespace sampleline::scenarios
