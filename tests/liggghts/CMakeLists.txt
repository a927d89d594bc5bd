# The LIGGGHTS reference engine (issue 13). The unit tests need no LIGGGHTS; the ones that
# run it (label `liggghts`: a few hundred particles, well under a minute) need the Debian
# `liggghts` and `openmpi-bin` packages (scripts/setup.sh).
sampleline_test(liggghts_unit_test
  SOURCES convex_mesh_test.cc contact_mapping_test.cc dump_reader_test.cc
          liggghts_ledger_test.cc
  LIBS sampleline_dem_liggghts sampleline_dem_lab FAST)
sampleline_test(liggghts_test
  SOURCES liggghts_pass_test.cc liggghts_adhesion_test.cc liggghts_entry_test.cc
          liggghts_incline_test.cc liggghts_heap_test.cc
  LIBS sampleline_dem_liggghts sampleline_dem_lab
  LABELS liggghts)
# Sweeps over threads, processes and MPI ranks (twin/sweep_shards.h): needs mpirun.
sampleline_test(sweep_parallel_test
  SOURCES sweep_parallel_test.cc
  LABELS mpi)
target_include_directories(sweep_parallel_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(sweep_parallel_test sampleline)
# The reference engine's lab runs by hand, each journaled (docs/dem.md, issue 31 item 3).
add_executable(liggghts_lab_run liggghts_lab_run.cc)
target_link_libraries(liggghts_lab_run PRIVATE sampleline_dem_lab)
target_include_directories(liggghts_lab_run PRIVATE ${PROJECT_SOURCE_DIR})
sampleline_warnings(liggghts_lab_run)
