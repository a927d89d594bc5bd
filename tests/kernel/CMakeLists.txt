sampleline_test(kernel_test
  SOURCES sim_time_test.cc event_queue_test.cc random_test.cc cvode_integrator_test.cc
          simulator_test.cc rotor_test.cc pacing_test.cc serial_vector_ops_test.cc
          run_stop_test.cc
  LIBS sampleline_kernel
  TIMING "Pacing.*"
  FAST)
sampleline_benchmark(kernel_bench SOURCES kernel_bench.cc LIBS sampleline_kernel)
