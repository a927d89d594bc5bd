// main() of every GoogleTest binary: sets the environment the tests rely on, then runs
// them. (gtest_discover_tests cannot pass several ENVIRONMENT entries in CMake 3.25.)

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  // Unit tests use LCM's in-process provider: no test sends packets unless it made its
  // own network namespace (docs/platform-notes.md).
  setenv("LCM_DEFAULT_URL", "memq://", 0);
  setenv("SAMPLELINE_SOURCE_DIR", SAMPLELINE_SOURCE_DIR, 0);
  setenv("SAMPLELINE_BINARY_DIR", SAMPLELINE_BINARY_DIR, 0);
  ::testing::InitGoogleTest(&argc, argv);
  const int failed = RUN_ALL_TESTS();
  // A suite whose SetUpTestSuite (or TearDownTestSuite, or a global environment) failed:
  // gtest marks its tests "[  SKIPPED ]", and ctest's rule for GoogleTest binaries, a regular
  // expression on that mark, then reads the failure as a skip whatever the exit status
  // (found when a suite's set-up run began to exit 1). An abort is a failure to ctest.
  const ::testing::UnitTest& tests = *::testing::UnitTest::GetInstance();
  bool set_up_failed = tests.ad_hoc_test_result().Failed();
  for (int i = 0; i < tests.total_test_suite_count(); ++i) {
    const ::testing::TestSuite& suite = *tests.GetTestSuite(i);
    if (!suite.ad_hoc_test_result().Failed()) continue;
    std::fprintf(stderr, "test_main: %s: SetUpTestSuite or TearDownTestSuite failed (above)\n",
                 suite.name());
    set_up_failed = true;
  }
  if (set_up_failed) std::abort();
  return failed;
}
