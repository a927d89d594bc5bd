# The stations of the sampling line (plant.md). Depends on the kernel and Boost.Math only:
# nothing here may use Bullet or LCM.
set(SAMPLELINE_PLANT_SOURCES
  line_events.cc
  mass_balance.cc
  cycle_book.cc
  feeders.cc
  primary_cutter.cc
  pile.cc
  pile_shape.cc
  pile_realisation.cc
  pile_overdispersion.cc
  pile_body_front.cc
  belt_2_burden.cc
  segregation_landing.cc
  belts.cc
  vezin_feed.cc
  vezin_pass.cc
  vezin.cc
  collector.cc
  reject_return.cc
  geometric_pass.cc
  edge_rebound_fit.cc
  extraction.cc
  statistics.cc
  checks.cc
  line.cc
)
# The pile segregation field is written separately; until segregation.cc exists, a
# non-segregating implementation of the same class keeps the line buildable.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/segregation.cc)
  list(APPEND SAMPLELINE_PLANT_SOURCES segregation.cc segregation_ode.cc segregation_parameters.cc)
else()
  list(APPEND SAMPLELINE_PLANT_SOURCES segregation_fallback.cc)
endif()

add_library(sampleline_plant_models ${SAMPLELINE_PLANT_SOURCES})
target_include_directories(sampleline_plant_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sampleline_plant_models PUBLIC sampleline_kernel Boost::boost)
sampleline_warnings(sampleline_plant_models)

# The plant's boundary headers, header-only: what a cutter-pass model (dem/) needs from the
# plant without linking its stations. line_events.h is not part of it: its ToString
# functions live in line_events.cc.
add_library(sampleline_plant_boundary INTERFACE)
target_include_directories(sampleline_plant_boundary INTERFACE ${PROJECT_SOURCE_DIR})
target_sources(sampleline_plant_boundary INTERFACE
  FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES config.h cutter_pass.h)
target_link_libraries(sampleline_plant_models PUBLIC sampleline_plant_boundary)

# Fitting the segregation model to discharge curves (docs/segregation.md, "Fitting the
# model"): its own library, as it needs Eigen, which the stations do not.
add_library(sampleline_segregation_fit
  segregation_trip.cc segregation_least_squares.cc segregation_fit.cc landing_kernel_fit.cc)
target_link_libraries(sampleline_segregation_fit PUBLIC sampleline_plant_models Eigen3::Eigen)
sampleline_warnings(sampleline_segregation_fit)
