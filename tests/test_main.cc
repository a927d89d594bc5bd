// main() of every GoogleTest binary: sets the environment the tests rely on, then runs
// them. (gtest_discover_tests cannot pass several ENVIRONMENT entries in CMake 3.25.)

#include <gtest/gtest.h>

#include <cstdlib>

int main(int argc, char** argv) {
  // Unit tests use LCM's in-process provider: no test sends packets unless it made its
  // own network namespace (docs/platform-notes.md).
  setenv("LCM_DEFAULT_URL", "memq://", 0);
  setenv("SAMPLELINE_SOURCE_DIR", SAMPLELINE_SOURCE_DIR, 0);
  setenv("SAMPLELINE_BINARY_DIR", SAMPLELINE_BINARY_DIR, 0);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
