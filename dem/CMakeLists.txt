# The Bullet particle stage for cutter passes (issue #5, docs/dem.md).
add_library(sampleline_dem
  contact_law.cc
  impulse_contact_law.cc
  hertz_mindlin_contact_law.cc
  contact_laws.cc
  contact_table.cc
  bullet_globals.cc
  task_scheduler.cc
  particle_world.cc
  cutter.cc
  pass_leftovers.cc
  rest_angle.cc
  stream_generator.cc
  head_pulley_discharge.cc
  vtk_writer.cc
  bullet_pass_model.cc
  calibration.cc
  calibration_design.cc
  calibration_jobs.cc
  calibration_journal.cc
  calibration_report.cc
  heap_surface.cc
  draw_down_test.cc
  lab_tools.cc
  pour_inlet.cc
  svg_plot.cc
  size_spread_pass_model.cc
  belt_transfer_active_zone.cc
  belt_transfer_belt.cc
  belt_transfer_discharge.cc
  belt_transfer_experiment.cc
  belt_transfer_landing.cc
)
target_include_directories(sampleline_dem PUBLIC ${PROJECT_SOURCE_DIR})
# Of the plant only its boundary headers (cutter_pass.h, config.h), not its stations.
target_link_libraries(sampleline_dem PUBLIC sampleline_kernel sampleline_plant_boundary
                                            PkgConfig::BULLET Threads::Threads)
sampleline_warnings(sampleline_dem)
# The virtual calibration runs as `sampleline calibrate` (twin/calibrate_command.h).
add_subdirectory(liggghts)
