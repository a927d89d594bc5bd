# The particle engines for cutter passes (docs/dem.md): Bullet here, LIGGGHTS in liggghts/;
# the virtual lab that calibrates and measures them in lab/, a target of its own above both.
# The engines' configuration, header-only: what the scenario schema (scenarios/) binds its
# dem.* keys to, without linking an engine (as sampleline_plant_boundary is the plant's).
add_library(sampleline_dem_config INTERFACE)
target_include_directories(sampleline_dem_config INTERFACE ${PROJECT_SOURCE_DIR})
target_sources(sampleline_dem_config INTERFACE
  FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR} FILES dem_config.h liggghts/liggghts_config.h)

add_library(sampleline_dem
  contact_law.cc
  rest_angle.cc
  impulse_contact_law.cc
  hertz_mindlin_contact_law.cc
  contact_laws.cc
  contact_table.cc
  bullet_globals.cc
  task_scheduler.cc
  particle_world.cc
  cutter.cc
  pass_leftovers.cc
  pass_ledger.cc
  stream_generator.cc
  head_pulley_discharge.cc
  vtk_writer.cc
  bullet_pass_model.cc
  size_spread_pass_model.cc
)
target_include_directories(sampleline_dem PUBLIC ${PROJECT_SOURCE_DIR})
# Of the plant only its boundary headers (cutter_pass.h, config.h), not its stations.
target_link_libraries(sampleline_dem PUBLIC sampleline_kernel sampleline_plant_boundary
                                            sampleline_dem_config PkgConfig::BULLET Threads::Threads)
sampleline_warnings(sampleline_dem)
add_subdirectory(liggghts)
add_subdirectory(lab)
