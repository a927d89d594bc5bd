# The LIGGGHTS reference engine (issue 13). The unit tests need no LIGGGHTS; the ones that
# run it (label `liggghts`: a few hundred particles, well under a minute) need the Debian
# `liggghts` and `openmpi-bin` packages (scripts/setup.sh).
sampleline_test(liggghts_unit_test
  SOURCES convex_mesh_test.cc contact_mapping_test.cc dump_reader_test.cc
          liggghts_ledger_test.cc
  LIBS sampleline_dem_liggghts sampleline_dem_lab FAST)
sampleline_test(liggghts_test
  SOURCES liggghts_pass_test.cc liggghts_adhesion_test.cc liggghts_entry_test.cc
          liggghts_incline_test.cc
  LIBS sampleline_dem_liggghts sampleline_dem_lab
  LABELS liggghts)
# Sweeps over threads, processes and MPI ranks (twin/sweep_shards.h): needs mpirun.
sampleline_test(sweep_parallel_test
  SOURCES sweep_parallel_test.cc
  LABELS mpi)
target_include_directories(sweep_parallel_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(sweep_parallel_test sampleline)
