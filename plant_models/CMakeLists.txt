# The plant (the study), in four layers over its vocabulary (docs/architecture.md):
#   plant_models/            configuration, the pass boundary, events, the mass ledger,
#                            the cutters' geometry, extraction and statistics
#   plant_models/pile/       the increment as a pile on the belts and its segregation
#   plant_models/checks/     timing checks, sampling rules and the cycle's prediction
#   plant_models/stations/   the stations, the cycle book and the line that wires them
#   plant_models/fits/       fits of the plant's models to measured curves (Eigen)
# Depends on the kernel and Boost.Math only: nothing here may use Bullet or LCM.
add_library(sampleline_plant_models
  line_events.cc
  mass_balance.cc
  extraction.cc
  statistics.cc
  paired_difference.cc
  failure_rate.cc
  vezin_geometry.cc
  cutter_at_stream.cc
  expected_counts.cc
  primary_kinematics.cc
  pile/pile.cc
  pile/pile_trip_cache.cc
  pile/pile_shape.cc
  pile/pile_realisation.cc
  pile/pile_body_front.cc
  pile/belt_2_burden.cc
  pile/segregation.cc
  pile/segregation_circulation.cc
  pile/segregation_ode.cc
  pile/segregation_parameters.cc
  pile/segregation_landing.cc
  checks/checks.cc
  checks/check_margin.cc
  stations/cycle_book.cc
  stations/feeders.cc
  stations/primary_cutter.cc
  stations/belts.cc
  stations/vezin_feed.cc
  stations/vezin_pass.cc
  stations/vezin.cc
  stations/collector.cc
  stations/reject_return.cc
  stations/geometric_pass.cc
  stations/line.cc
)
target_include_directories(sampleline_plant_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sampleline_plant_models PUBLIC sampleline_kernel Boost::boost)
sampleline_warnings(sampleline_plant_models)

# The plant's boundary headers, header-only: what a cutter-pass model (dem/) needs from the
# plant without linking its stations. line_events.h is not part of it: its ToString
# functions live in line_events.cc.
add_library(sampleline_plant_boundary INTERFACE)
target_include_directories(sampleline_plant_boundary INTERFACE ${PROJECT_SOURCE_DIR})
target_sources(sampleline_plant_boundary INTERFACE
  FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES config.h cutter_pass.h number_text.h)
target_link_libraries(sampleline_plant_models PUBLIC sampleline_plant_boundary)

# Fitting the plant's models to measured curves (docs/segregation.md, "Fitting the model";
# the geometric model's edge rebound): its own library, as it needs Eigen, which the
# stations do not.
add_library(sampleline_plant_fits
  fits/segregation_trip.cc fits/segregation_least_squares.cc fits/segregation_fit.cc
  fits/landing_kernel_fit.cc fits/edge_rebound_fit.cc)
target_link_libraries(sampleline_plant_fits PUBLIC sampleline_plant_models Eigen3::Eigen)
sampleline_warnings(sampleline_plant_fits)
