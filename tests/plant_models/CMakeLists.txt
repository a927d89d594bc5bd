sampleline_test(plant_models_test
  SOURCES extraction_test.cc statistics_test.cc geometric_pass_test.cc pile_shape_test.cc
          checks_test.cc line_test.cc cutter_at_stream_test.cc
  LIBS sampleline_plant_models FAST)
# The paired statistics of a what-if against its baseline (issue 27 item 1).
sampleline_test(plant_paired_difference_test SOURCES paired_difference_test.cc
  LIBS sampleline_plant_models FAST)
# How often a check fails over many cycles, with its exact interval (issue 27 item 2).
sampleline_test(plant_failure_rate_test SOURCES failure_rate_test.cc
  LIBS sampleline_plant_models FAST)
# One test per station: each builds that station (with the kernel and the cycle book it
# writes to), never the whole line.
sampleline_test(plant_feeders_test SOURCES feeders_test.cc LIBS sampleline_plant_models FAST)
sampleline_test(plant_primary_cutter_test SOURCES primary_cutter_test.cc LIBS sampleline_plant_models FAST)
sampleline_test(plant_belts_test SOURCES belts_test.cc LIBS sampleline_plant_models FAST)
sampleline_test(plant_vezin_test SOURCES vezin_test.cc LIBS sampleline_plant_models FAST)
sampleline_test(plant_collector_test SOURCES collector_test.cc LIBS sampleline_plant_models FAST)
# Whole-line runs: the mass balance at every event over ten cycles, and each fault
# (about 2 s together on one core).
sampleline_test(plant_line_runs_test
  SOURCES line_balance_test.cc line_faults_test.cc line_replicates_test.cc line_bed_layers_test.cc
  LIBS sampleline_plant_models FAST)

sampleline_test(segregation_test SOURCES segregation_test.cc LIBS sampleline_plant_models FAST)
sampleline_test(segregation_ode_test SOURCES segregation_ode_test.cc LIBS sampleline_plant_models FAST)
sampleline_test(segregation_fit_test SOURCES segregation_fit_test.cc LIBS sampleline_plant_fits FAST)
sampleline_benchmark(segregation_fit_bench SOURCES segregation_fit_bench.cc LIBS sampleline_plant_fits)
sampleline_benchmark(segregation_bench SOURCES segregation_bench.cc LIBS sampleline_plant_models)
# Each replicate's pile as whole particles, and the overdispersion estimator (issue 14 item 4).
# The estimator is test-only code (no model calls it yet), so it lives here.
sampleline_test(plant_pile_realisation_test SOURCES pile_realisation_test.cc pile_overdispersion.cc
  LIBS sampleline_plant_models FAST)
# The geometric model's edge rebound fitted to particle passes (issue 12; synthetic data).
sampleline_test(edge_rebound_fit_test SOURCES edge_rebound_fit_test.cc LIBS sampleline_plant_fits FAST)
# The transfer's landing spread and its measurement on particle runs (issue 14).
sampleline_test(segregation_landing_test SOURCES segregation_landing_test.cc
  LIBS sampleline_plant_fits FAST)
sampleline_test(belt_2_burden_test SOURCES belt_2_burden_test.cc LIBS sampleline_plant_models FAST)
# The burdens' trips reused by their exact inputs (issue 27 item 9, pile_trip_cache.h).
sampleline_test(pile_trip_cache_test SOURCES pile_trip_cache_test.cc LIBS sampleline_plant_models FAST)
