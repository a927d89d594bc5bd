# The LIGGGHTS reference engine (issue 13, docs/dem.md "LIGGGHTS"): LIGGGHTS runs as a child
# process (`liggghts`, `mpirun`), so nothing here links it.
add_library(sampleline_dem_liggghts
  convex_mesh.cc
  contact_mapping.cc
  dump_reader.cc
  child_process.cc
  launcher.cc
  pass_script.cc
  entry_plan.cc
  pass_outcome.cc
  liggghts_pass_model.cc
)
target_link_libraries(sampleline_dem_liggghts PUBLIC sampleline_dem)
sampleline_warnings(sampleline_dem_liggghts)
