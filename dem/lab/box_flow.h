#pragma once

// The box-flow (slump) test of the study's calibration, the second of its three lab tests
// (docs/physics.md: free flow, box flow, central flow). A box is filled by the same level rain as
// the central-flow test (lab_box.h), its front wall (the gate) is taken away, the material
// flows out over the floor's edge, and the angle of the slope left standing between the back
// wall and the gate is the slump plane's. The study gives no lab figure for it: it is
// reported beside the ore's internal friction angle (59 deg, docs/physics.md) as a plausibility
// figure, not a target (issue 31 item 1). Quasi-2D as the central-flow test: 2 top sizes
// deep, steel walls and floor.

#include <cstdint>
#include <functional>
#include <vector>

#include "dem/dem_config.h"
#include "dem/lab/lab_box.h"
#include "plant_models/config.h"

namespace sampleline::dem {

/// The box, sized for the plant's ore (d_max = 15 mm) by BoxFlowBoxFor's rule: the slope is
/// read from the gate's foot to its rim (lab_box.h FitFlank); one as shallow as 30 deg (as
/// the central-flow test's rule, draw_down.h) rising 0.85 of a 4 d_max fill ends 88 mm from
/// the gate, so the box is 6 d_max = 90 mm long (a slope whose rim lies in the far third is
/// flagged), 2 d_max deep; about 2700 particles fill it 4 d_max.
struct BoxFlowOptions {
  double box_length_m = 0.09;
  double box_depth_m = 0.03;
  LabBoxFill fill;
};

/// The bed and its cost (lab_box.h LabBoxRunStats), and what flowed out past the gate.
struct BoxFlowResult : LabBoxRunStats {
  int flowed_out = 0;
  Flank slope;  // from the gate towards the back wall
};

/// The box of BoxFlowOptions' rule for `material`'s top size d_max: 6 d_max long, 2 d_max
/// deep (the defaults are this box for the plant's ore).
BoxFlowOptions BoxFlowBoxFor(const plant::MaterialConfig& material);

/// Every tenth of a second of the drain: the time since the gate opened, the particles out,
/// the surface profile (m, bin 0 at the gate) and the slope read off it then.
using BoxFlowTrace = std::function<void(double drain_s, int flowed_out,
                                        const std::vector<double>& surface, const Flank& slope)>;

/// @throws std::invalid_argument when the box cannot hold the particles.
BoxFlowResult RunBoxFlowTest(const DemConfig& config, const plant::MaterialConfig& material,
                             int count, std::uint64_t seed, const BoxFlowOptions& options = {},
                             const BoxFlowTrace& trace = {});

}  // namespace sampleline::dem
