# The virtual lab (docs/calibration.md, docs/segregation.md): the lab tests that calibrate
# the particle engines' material (drop, heap, draw-down), their designed experiment, journal
# and report, and the belt-transfer experiment. It drives the engines; no engine includes it.
# Run as `sampleline calibrate` (twin/cli/calibrate_command.h).
add_library(sampleline_dem_lab
  lab_tools.cc
  pour_inlet.cc
  heap_surface.cc
  calibration.cc
  lab_box.cc
  draw_down.cc
  box_flow.cc
  incline.cc
  liggghts_heap.cc
  calibration_lab_run.cc
  calibration_design.cc
  calibration_jobs.cc
  calibration_journal.cc
  calibration_report.cc
  svg_plot.cc
  belt_transfer_active_zone.cc
  belt_transfer_belt.cc
  belt_transfer_discharge.cc
  belt_transfer_landing.cc
  belt_transfer_pile.cc
  belt_transfer_experiment.cc
)
# The reference engine's lab tests (liggghts_heap.h) drive LIGGGHTS as a child process.
target_link_libraries(sampleline_dem_lab PUBLIC sampleline_dem sampleline_dem_liggghts)
sampleline_warnings(sampleline_dem_lab)
