add_library(sampleline_kernel
  sim_time.cc
  random.cc
  event_queue.cc
  cvode_integrator.cc
  serial_vector_ops.cc
  simulator.cc
)
target_include_directories(sampleline_kernel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sampleline_kernel PUBLIC SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                                               SUNDIALS::sunmatrixdense_shared SUNDIALS::sunmatrixband_shared
                                               SUNDIALS::sunlinsoldense_shared SUNDIALS::sunlinsolband_shared
                                               SUNDIALS::sunnonlinsolfixedpoint_shared)
sampleline_warnings(sampleline_kernel)
# Bit-identical to SUNDIALS' own vector operations only without fused multiply-adds
# (kernel/serial_vector_ops.h).
set_source_files_properties(serial_vector_ops.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
