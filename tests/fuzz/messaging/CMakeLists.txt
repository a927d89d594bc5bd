# Fuzz targets of messaging/ (issue #17 item 6), add_subdirectory'd by tests/fuzz/.
# Seeds in tests/fuzz/corpus/<target>/, issue #17's reproducers in
# tests/fuzz/regressions/<target>/ (tests/fuzz/messaging/make_corpus.py writes both).
sampleline_add_fuzzer(lcm_log_reader SOURCES lcm_log_reader_fuzz.cc
                      LIBS sampleline_messaging sampleline_plant_models)
sampleline_add_fuzzer(udpm_parser SOURCES udpm_parser_fuzz.cc LIBS sampleline_messaging)
sampleline_add_fuzzer(lcm_decoders SOURCES lcm_decoders_fuzz.cc LIBS sampleline_messaging)
