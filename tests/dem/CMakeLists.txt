# The engines' parts, each without a whole pass (about 10 s together).
sampleline_test(dem_test
  SOURCES contact_law_test.cc bullet_globals_test.cc task_scheduler_test.cc world_test.cc
          stream_generator_test.cc hertz_mindlin_test.cc head_pulley_discharge_test.cc
          size_spread_test.cc cutter_test.cc pass_leftovers_test.cc homogeneity_test.cc
          pass_ledger_test.cc heap_surface_test.cc bed_layers_test.cc
          transfer_trajectory_test.cc pour_inlet_test.cc incline_test.cc lab_box_test.cc
  LIBS sampleline_dem_lab sampleline_plant_models
  FAST)
# Whole Bullet passes (about a minute), and the lab's journal runs real heaps (half a minute).
sampleline_test(dem_pass_test SOURCES pass_test.cc LIBS sampleline_dem sampleline_plant_models FAST)
sampleline_test(dem_lab_journal_test SOURCES calibration_journal_test.cc LIBS sampleline_dem_lab FAST)
# The virtual lab and a reduced designed experiment: their own binary and label.
sampleline_test(dem_calibration_test
  SOURCES calibration_test.cc
  LIBS sampleline_dem_lab
  LABELS slow)
# The belt-transfer experiment's parts (issue 14).
sampleline_test(dem_belt_transfer_test SOURCES belt_transfer_test.cc LIBS sampleline_dem_lab FAST)
sampleline_benchmark(dem_bench SOURCES dem_bench.cc LIBS sampleline_dem_lab)
# The particle stage in the whole line: three cycles of the original settings at a 1 deg
# edge angle (~18 s of CPU on this machine): its own binary and label.
sampleline_test(dem_line_test SOURCES line_cycles_test.cc LIBS sampleline_dem sampleline_plant_models
  LABELS slow)
