# The LIGGGHTS reference engine (issue 13). The unit tests need no LIGGGHTS; the ones that
# run it (label `liggghts`: a few hundred particles, well under a minute) need the Debian
# `liggghts` and `openmpi-bin` packages (scripts/setup.sh).
sampleline_test(liggghts_unit_test
  SOURCES convex_mesh_test.cc contact_mapping_test.cc dump_reader_test.cc
  LIBS sampleline_dem_liggghts)
sampleline_test(liggghts_test
  SOURCES liggghts_pass_test.cc liggghts_adhesion_test.cc
  LIBS sampleline_dem_liggghts
  LABELS liggghts)
