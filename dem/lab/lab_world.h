#pragma once

// A particle world outside a cutter pass (the virtual lab of calibration.h, tests): the
// configuration's contact law for the given classes, its own task scheduler, and Bullet's
// globals owned for the world's lifetime (so no pass model may be alive meanwhile).

#include <memory>
#include <vector>

#include "dem/bullet_globals.h"
#include "dem/contact_laws.h"
#include "dem/contact_table.h"
#include "dem/dem_config.h"
#include "dem/particle_world.h"
#include "dem/task_scheduler.h"

namespace sampleline::dem {

struct LabWorld {
  LabWorld(const DemConfig& config, const std::vector<double>& class_diameters_m,
           double density_kg_per_m3, int threads)
      : law(MakeContactLaw(config)),
        table(*law, class_diameters_m, density_kg_per_m3),
        scheduler(threads),
        globals(StageBulletGlobals(*law, &scheduler)),
        world(config, table, scheduler, globals) {}
  std::unique_ptr<const ContactLaw> law;
  ContactTable table;
  DemTaskScheduler scheduler;
  BulletGlobals globals;
  ParticleWorld world;
};

}  // namespace sampleline::dem
