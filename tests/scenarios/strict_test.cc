// Issue 17's reproducers for the scenario and sweep loaders: every bad input is one
// located line (FILE:LINE:COL: KEY: PROBLEM), never a crash, a silent misreading or an
// error only `run` would find.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenarios/scenario.h"

namespace sampleline::scenarios {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    LoadScenarioText(text, "test.yaml", ParseOverrides(sets));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

// `error` starts with `prefix` (the location, key and problem) and is one line.
void ExpectError(const std::string& error, const std::string& prefix) {
  EXPECT_EQ(error.rfind(prefix, 0), 0u) << "got: " << error << "\nwant: " << prefix << "...";
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

TEST(Strict, IntegersAreDecimalDigitsOnly) {
  // seed: 1e3 ran as seed 1; in sweeps -1 became 2^64-1, 12abc 12 and 0x10 0.
  for (const std::string v : {"1e3", "-1", "12abc", "0x10", "1.0", "+5", "7x"}) {
    ExpectError(ErrorOf("name: t\nseed: " + v + "\n"),
                "test.yaml:2:7: seed: expected a whole number (decimal digits only)");
  }
  ExpectError(ErrorOf("name: t\nseed: 18446744073709551616\n"),
              "test.yaml:2:7: seed: out of range");
  EXPECT_EQ(LoadScenarioText("name: t\nseed: 18446744073709551615\n", "t.yaml").line.seed,
            18446744073709551615ull);
  ExpectError(ErrorOf("name: t\ncycles: 1e1\n"), "test.yaml:2:9: cycles: expected a whole number");
}

// Issue 30: a vezin figure stated at `radius` needs its radius, and a radius means nothing
// at another reference; each refusal names the key the file gave, with its line.
TEST(Strict, AStatedRadiusGoesWithItsReference) {
  ExpectError(ErrorOf("name: t\nvezin: {aperture_at: radius}\n"),
              "test.yaml:2:22: vezin.aperture_at: vezin.aperture_radius_mm: is not set, but "
              "vezin.aperture_at is 'radius'");
  ExpectError(ErrorOf("name: t\nvezin: {cutter_speed_radius_mm: 120}\n"),
              "test.yaml:2:33: vezin.cutter_speed_radius_mm: is given, but "
              "vezin.cutter_speed_at is not 'radius', so nothing reads it");
  ExpectError(ErrorOf("name: t\nvezin: {aperture_at: centre, aperture_mm: 250}\n"),
              "test.yaml:2:43: vezin.aperture_mm: is not narrower than twice the radius it is "
              "stated at (2 x 117.08");
  // Given together they load: 60 mm at 120 mm.
  const Scenario sc = LoadScenarioText(
      "name: t\nvezin: {aperture_at: radius, aperture_radius_mm: 120}\n", "t.yaml");
  EXPECT_EQ(sc.line.vezin.aperture_at, plant::StreamRadius::kRadius);
  EXPECT_DOUBLE_EQ(sc.line.vezin.aperture_radius_m, 0.120);
}

TEST(Strict, NumbersAreDecimalAndRepresentable) {
  for (const std::string v : {"0x10", "inf", "nan", ".inf", "3 mm", "1e"}) {
    ExpectError(ErrorOf("name: t\nvezin: {aperture_mm: " + v + "}\n"),
                "test.yaml:2:22: vezin.aperture_mm: expected a number");
  }
  ExpectError(ErrorOf("name: t\nvezin: {aperture_mm: 1e-400}\n"),
              "test.yaml:2:22: vezin.aperture_mm: out of range (too close to 0 to represent)");
  // A representable tiny value is a range error at its key, not a failure in the run
  // ("simulated time out of range: 3.9e150 s").
  ExpectError(ErrorOf("name: t\nstate_sample_period_s: 1e-300\n"),
              "test.yaml:2:24: state_sample_period_s: out of range (value 1e-300; allowed: 0 or "
              "a number >= 0.001");
  ExpectError(ErrorOf("name: t\nvezin: {rotor: {drag_n_m_s: 1e-300}}\n"),
              "test.yaml:2:29: vezin.rotor.drag_n_m_s: out of range");
}

TEST(Strict, DuplicateComplexAndEmptyKeysAreLocated) {
  ExpectError(ErrorOf("name: t\nseed: 1\nseed: 2\n"),
              "test.yaml:3:1: seed: duplicate key (first at line 2)");
  ExpectError(ErrorOf("name: t\nvezin:\n  aperture_mm: 30\n  aperture_mm: 60\n"),
              "test.yaml:4:3: vezin.aperture_mm: duplicate key (first at line 3)");
  // Was "yaml-cpp bad conversion", exit 3.
  ExpectError(ErrorOf("name: t\n? [a, b]\n: 1\n"), "test.yaml:2:3: complex keys are not allowed");
  ExpectError(ErrorOf("name: t\n? {a: 1}\n: 1\n"), "test.yaml:2:3: complex keys are not allowed");
  ExpectError(ErrorOf("name: t\n~: 1\n"), "test.yaml:2:1: empty key");
}

TEST(Strict, NullAndEmptyValuesAreLocated) {
  ExpectError(ErrorOf("name: t\nseed:\n"), "test.yaml:2:1: seed: has no value");
  ExpectError(ErrorOf("name: t\nseed: ~\n"), "test.yaml:2:1: seed: has no value");
  ExpectError(ErrorOf("name: t\nvezin: {aperture_mm: null}\n"),
              "test.yaml:2:9: vezin.aperture_mm: has no value");
  ExpectError(ErrorOf("name: t\nvezin:\n"), "test.yaml:2:1: vezin: has no value");
  ExpectError(ErrorOf("name: t\nfaults: [~]\n"), "test.yaml:2:9: faults[0]: empty list item");
  ExpectError(ErrorOf("name: t\nvezin: {aperture_mm: ''}\n"),
              "test.yaml:2:22: vezin.aperture_mm: expected a number");
  ExpectError(ErrorOf("name: ''\n"), "test.yaml:1:7: name: not a safe name (value <empty>");
}

TEST(Strict, TextIsUtf8AndMessagesStayOneLine) {
  // Was accepted by validate, then the run died writing results.json.
  ExpectError(ErrorOf("name: bad\xffname\n"),
              "test.yaml:1:10: the text is not valid UTF-8 (value \\xff");
  ExpectError(ErrorOf("name: t\ndescription: \"a\\x01b\"\n"),
              "test.yaml:2:14: description: control character or invalid UTF-8 in the value "
              "(value a\\x01b");
  // A newline inside a value is shown as \n: the message stays one line.
  const std::string e = ErrorOf("name: t\nfaults: [{kind: \"sensor\\nmiss\", time_s: 5}]\n");
  ExpectError(e, "test.yaml:2:17: faults[0].kind: unknown fault kind");
  EXPECT_NE(e.find("sensor\\nmiss"), std::string::npos) << e;
  // Multi-byte UTF-8 is fine in free text.
  EXPECT_NO_THROW(LoadScenarioText("name: t\ndescription: Übergabe 15 µm\n", "t.yaml"));
}

TEST(Strict, NamesAreNotPaths) {
  for (const std::string v :
       {"/tmp/x", "../../x", "..", ".", "a/b", "a\\\\b", "-x", "'a b'", "a:b", "a*"}) {
    const std::string e = ErrorOf("name: " + v + "\n");
    EXPECT_NE(e.find("name: not a safe name"), std::string::npos) << v << ": " << e;
    EXPECT_EQ(e.rfind("test.yaml:1:7:", 0), 0u) << v << ": " << e;
  }
  EXPECT_EQ(LoadScenarioText("name: cds_original-2.v3\n", "t.yaml").line.name, "cds_original-2.v3");
  ExpectError(ErrorOf("name: " + std::string(65, 'a') + "\n"), "test.yaml:1:7: name: not a safe");
}

TEST(Strict, YamlLibraryErrorsAreLocated) {
  ExpectError(ErrorOf("name: t\nseed: *nowhere\n"), "test.yaml:2:7: YAML syntax error");
  ExpectError(ErrorOf("name: t\nx: " + std::string(3000, '[') + "\n"), "test.yaml:");
  // Aliases multiply nodes: a few lines may not make the loader walk millions.
  std::string laughs = "name: t\na0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 9; ++i) {
    const std::string n = std::to_string(i);
    const std::string p = "*a" + std::to_string(i - 1);
    laughs.append("a").append(n).append(": &a").append(n).append(" [").append(p);
    for (int k = 0; k < 9; ++k) laughs.append(", ").append(p);
    laughs.append("]\n");
  }
  const std::string e = ErrorOf(laughs);
  EXPECT_NE(e.find("too many YAML nodes"), std::string::npos) << e;
  EXPECT_EQ(e.rfind("test.yaml:", 0), 0u) << e;
}

// Issue 17 item 8: files that validated, then failed in run without a location.
TEST(Strict, ValuesRunWouldRejectAreRejectedAtLoadWithALocation) {
  ExpectError(ErrorOf("name: t\ndem: {thread: 2}\n"),
              "test.yaml:2:7: dem.thread: unknown key (did you mean 'threads'?)");
  ExpectError(ErrorOf("name: t\nfaults: [{kind: belt_stop, time_s: 30, duration_s: 0, target: "
                      "sample_belt_1}]\n"),
              "test.yaml:2:52: faults[0].duration_s: out of range");
  ExpectError(ErrorOf("name: t\nfaults: [{kind: feeder_trip, time_s: 30, target: feeder_1}]\n"),
              "test.yaml:2:10: faults[0].duration_s: required for feeder_trip");
  ExpectError(ErrorOf("name: t\nmaterial: {repose_angle_deg: 90}\n"),
              "test.yaml:2:30: material.repose_angle_deg: out of range");
  ExpectError(ErrorOf("name: t\nfeed: {composition_drift_pct: 55}\n"),
              "test.yaml:2:31: feed.composition_drift_pct: would take the finest class's fraction "
              "(25 %) outside (0, 100) %");
  ExpectError(ErrorOf("name: t\nvezin: {aperture_mm: 1000}\n"),
              "test.yaml:2:22: vezin.aperture_mm: is not narrower than the diameter of the "
              "stream's inner edge");
  ExpectError(ErrorOf("name: t\nvezin: {edge_angle_deg: 90}\n"),
              "test.yaml:2:25: vezin.edge_angle_deg: out of range");
  ExpectError(ErrorOf("name: t\nmaterial: {bulk_density_g_per_cm3: 3}\n"),
              "test.yaml:2:36: material.bulk_density_g_per_cm3: is above the particle density");
  // 128 classes: run said "at most 127" (the bus message's limit).
  std::string classes = "name: t\nmaterial:\n  top_size_mm: 200\n  classes:\n";
  for (int i = 0; i < 128; ++i)
    classes += "    - {size_mm: " + std::to_string(i + 1) +
               ", mass_fraction_pct: " + (i == 0 ? "0.8" : "0.78125") + "}\n";
  ExpectError(ErrorOf(classes),
              "test.yaml:5:5: material.classes: too many items (value 128 items; allowed: at "
              "most 127)");
  // The particle stage's lips must fit inside the stream centre's radius (dem/cutter.cc
  // threw): at r_e = 60 mm the 60 mm sector exists (2 x 60 mm > A) but the stream centre,
  // 60 + 20 = 80 mm out, is within 20 + 100 mm of lips.
  ExpectError(ErrorOf("name: t\npass_model: dem\nvezin: {cutting_radius_mm: 60}\n"
                      "dem: {lip_margin_m: 0.1}\n"),
              "test.yaml:3:28: vezin.cutting_radius_mm: puts the stream centre (80 mm) within "
              "the particle stage's cutter lips");
  EXPECT_NO_THROW(LoadScenarioText(
      "name: t\nvezin: {cutting_radius_mm: 60}\ndem: {lip_margin_m: 0.1}\n", "t.yaml"));
  // No sector has the aperture's opening at the stream's inner edge (r_e = 30 mm < A / 2).
  ExpectError(ErrorOf("name: t\nvezin: {cutting_radius_mm: 30}\n"),
              "test.yaml:2:28: vezin.cutting_radius_mm: vezin.aperture_mm: is not narrower "
              "than the diameter of the stream's inner edge");
}

TEST(Strict, FaultsOutsideTheRunAreErrors) {
  // One cycle: cuts at 10 s, the cycle ends at 10 + 600 s. A fault at 5000 s was never
  // injected, silently.
  ExpectError(ErrorOf("name: t\nfaults: [{kind: sensor_miss, time_s: 5000}]\n"),
              "test.yaml:2:38: faults[0].time_s: is after the run's last cycle ends (610 s)");
  EXPECT_NO_THROW(LoadScenarioText(
      "name: t\ncycles: 9\nfaults: [{kind: sensor_miss, time_s: 5000}]\n", "t.yaml"));
  ExpectError(ErrorOf("name: t\nfaults: [{kind: sensor_miss, time_s: 5, duration_s: 3}]\n"),
              "test.yaml:2:53: faults[0].duration_s: a sensor miss has no duration");
  ExpectError(ErrorOf("name: t\nfaults: [{kind: feeder_trip, time_s: 5, duration_s: 3, target: "
                      "nope}]\n"),
              "test.yaml:2:64: faults[0].target: no feeder of that name");
}

TEST(Strict, SetFlagsAreValidatedLikeTheFileAndNamed) {
  EXPECT_EQ(ErrorOf("name: t\n", {"vezin.aperture_mm=abc"}),
            "--set vezin.aperture_mm=abc: expected a number (value abc; allowed: a number >= 1 "
            "and <= 1000 (mm))");
  ExpectError(ErrorOf("name: t\n", {"vezin.apperture_mm=45"}),
              "--set vezin.apperture_mm=45: unknown key (did you mean 'vezin.aperture_mm'?)");
  ExpectError(ErrorOf("name: t\n", {"vezin.aperture_mm"}),
              "--set vezin.aperture_mm: expected KEY=VALUE");
  ExpectError(ErrorOf("name: t\n", {"vezin.aperture_mm="}),
              "--set vezin.aperture_mm=: has no value");
  ExpectError(ErrorOf("name: t\n", {"material.moisture_pct=2"}),
              "--set material.moisture_pct=2: is not modelled");
  // The overlay comes before the cross-field checks, which blame the flag.
  ExpectError(ErrorOf("name: t\n", {"primary.cut_interval_s=100"}),
              "--set primary.cut_interval_s=100: vezin.delay_s: the vezin delay is not shorter");
  // ... or the file's key when the file gave it.
  ExpectError(ErrorOf("name: t\nvezin: {delay_s: 120}\n", {"primary.cut_interval_s=100"}),
              "test.yaml:2:18: vezin.delay_s: the vezin delay is not shorter");
  const Scenario s = LoadScenarioText(
      "name: t\nvezin: {aperture_mm: 60}\n", "t.yaml",
      ParseOverrides(
          {"vezin.aperture_mm=45", "faults=[{kind: sensor_miss, time_s: 20}]", "name=what_if"}));
  EXPECT_DOUBLE_EQ(s.line.vezin.aperture_m, 0.045);
  ASSERT_EQ(s.line.faults.size(), 1u);
  EXPECT_EQ(s.line.name, "what_if");
  // A section takes a mapping; its keys are checked like the file's.
  const Scenario v = LoadScenarioText("name: t\n", "t.yaml",
                                      ParseOverrides({"vezin={aperture_mm: 30, delay_s: 100}"}));
  EXPECT_DOUBLE_EQ(v.line.vezin.aperture_m, 0.030);
  EXPECT_DOUBLE_EQ(v.line.vezin.start_delay_s, 100.0);
  ExpectError(ErrorOf("name: t\n", {"vezin={aperture_mm: 0}"}),
              "--set vezin={aperture_mm: 0}: vezin.aperture_mm: out of range");
}

// Issue 33 finding 7: yaml-cpp's Load read the first document and dropped the rest, so
// "seed: 5" below was silently not applied.
TEST(Strict, ASecondYamlDocumentIsRefused) {
  // The second document starts on line 3, after the '---' of line 2.
  ExpectError(ErrorOf("name: t\n---\nname: u\nseed: 5\n"),
              "test.yaml:3:1: a second YAML document (after a '---' line) (allowed: one YAML "
              "document per file)");
  // An empty second document too: yaml-cpp places it after its '---' (line 3).
  ExpectError(ErrorOf("name: t\n---\n"), "test.yaml:3:1: a second YAML document");
  // One document with its start and end markers is one document.
  EXPECT_EQ(ErrorOf("---\nname: t\n...\n"), "(no error)");
  EXPECT_NE(ErrorOf("name: t\n", {"seed=1\n---\n2"}).find("a second YAML document"),
            std::string::npos);
}

// Issue 33 finding 7: two classes of one size were accepted.
TEST(Strict, DuplicateClassSizesAreRefused) {
  const std::string classes =
      "name: t\nmaterial:\n  classes:\n    - {size_mm: 2.5, mass_fraction_pct: 40}\n"
      "    - {size_mm: 6.3, mass_fraction_pct: 30}\n    - {size_mm: 6.30, mass_fraction_pct: "
      "30}\n";
  // Line 6 is the third class; its size is at column 17.
  ExpectError(ErrorOf(classes),
              "test.yaml:6:17: material.classes[2].size_mm: a class of that size is already "
              "listed (value 6.3 mm, as material.classes[1]; allowed: distinct sizes, one class "
              "each)");
  ExpectError(ErrorOf("name: t\n", {"material.classes=[{size_mm: 1, mass_fraction_pct: 50}, "
                                    "{size_mm: 1, mass_fraction_pct: 50}]"}),
              "--set material.classes=");
  EXPECT_NE(ErrorOf("name: t\n", {"material.classes=[{size_mm: 1, mass_fraction_pct: 50}, "
                                  "{size_mm: 1, mass_fraction_pct: 50}]"})
                .find("material.classes[1].size_mm: a class of that size is already listed"),
            std::string::npos);
}

class SweepFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sampleline_strict_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    Write("base.yaml", "name: base\n");
  }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::string ErrorOfSweep(const std::string& name) {
    try {
      LoadSweeps(dir_ / name);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "(no error)";
  }
  std::string F(const std::string& name) { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(SweepFiles, SeedsAndValuesAreStrictAndLocated) {
  for (const std::string v : {"-1", "12abc", "0x10", "1e3"}) {
    Write("s.yaml", "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\nvalues: [30]\nseed: " +
                        v + "\n");
    ExpectError(ErrorOfSweep("s.yaml"), F("s.yaml") + ":5:7: seed: expected a whole number");
  }
  Write("s.yaml", "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\nvalues: [30, ~]\n");
  ExpectError(ErrorOfSweep("s.yaml"), F("s.yaml") + ":4:9: values[1]: empty list item");
  Write("s.yaml", "name: s\nbase: base.yaml\nparameter: vezin.aperture_mm\nvalues: []\n");
  ExpectError(ErrorOfSweep("s.yaml"), F("s.yaml") + ":4:9: values: expected a non-empty list");
  Write("s.yaml", "name: s\nbase: nope.yaml\nparameter: vezin.aperture_mm\nvalues: [1]\n");
  ExpectError(ErrorOfSweep("s.yaml"), F("s.yaml") + ":2:7: base: no such file");
  // A cross-field error of one value is located at that value.
  Write("s.yaml",
        "name: s\nbase: base.yaml\nparameter: primary.cut_interval_s\nvalues: [600, 60]\n");
  ExpectError(ErrorOfSweep("s.yaml"),
              F("s.yaml") +
                  ":4:15: primary.cut_interval_s: vezin.delay_s: the vezin delay is not "
                  "shorter");
  // The sweep's own cycles apply before the base's cross-field checks.
  Write("base_fault.yaml", "name: b\nfaults: [{kind: sensor_miss, time_s: 2000}]\n");
  Write("s.yaml",
        "name: s\nbase: base_fault.yaml\nparameter: vezin.aperture_mm\nvalues: [30]\n"
        "cycles: 4\n");
  EXPECT_EQ(ErrorOfSweep("s.yaml"), "(no error)");
  Write("s.yaml", "name: ../x\nbase: base.yaml\nparameter: vezin.aperture_mm\nvalues: [30]\n");
  ExpectError(ErrorOfSweep("s.yaml"), F("s.yaml") + ":1:7: name: not a safe name");
  Write("s.yaml", "name: s\nbase: base.yaml\nparameter: name\nvalues: [30]\n");
  ExpectError(ErrorOfSweep("s.yaml"),
              F("s.yaml") + ":3:12: parameter: not a numeric scenario parameter");
}

TEST_F(SweepFiles, IncludesAreCappedInDepthAndCount) {
  Write("leaf.yaml", "name: leaf\nbase: base.yaml\nparameter: vezin.aperture_mm\nvalues: [30]\n");
  // A chain deeper than kMaxIncludeDepth study files.
  Write("d0.yaml", "name: d\ninclude: [leaf.yaml]\n");
  for (int i = 1; i <= kMaxIncludeDepth; ++i)
    Write("d" + std::to_string(i) + ".yaml",
          "name: d\ninclude: [d" + std::to_string(i - 1) + ".yaml]\n");
  EXPECT_EQ(ErrorOfSweep("d" + std::to_string(kMaxIncludeDepth - 1) + ".yaml"), "(no error)");
  ExpectError(ErrorOfSweep("d" + std::to_string(kMaxIncludeDepth) + ".yaml"),
              F("d0.yaml") + ":2:10: include: includes nest too deep");
  // A file that includes itself stops at the depth cap, not in a loop.
  Write("self.yaml", "name: s\ninclude: [self.yaml]\n");
  ExpectError(ErrorOfSweep("self.yaml"), F("self.yaml") + ":2:10: include: includes nest too deep");
  // Amplification: each file includes the next four times (4^4 = 256 sweeps from 5 files).
  Write("a0.yaml", "name: a\ninclude: [leaf.yaml, leaf.yaml, leaf.yaml, leaf.yaml]\n");
  for (int i = 1; i < 4; ++i) {
    const std::string p = "a" + std::to_string(i - 1) + ".yaml";
    Write("a" + std::to_string(i) + ".yaml",
          "name: a\ninclude: [" + p + ", " + p + ", " + p + ", " + p + "]\n");
  }
  // Issue 33: the second inclusion of leaf.yaml is a second sweep named "leaf" (they would
  // share a folder), refused at once: line 2, column 22 of a0.yaml is its second item.
  const std::string e = ErrorOfSweep("a3.yaml");
  EXPECT_NE(e.find("a0.yaml:2:22: include: sweep name 'leaf' is already used by leaf.yaml"),
            std::string::npos)
      << e;
  // The file cap with distinct sweeps: 65 leaves in one study, the 65th (line 67: the
  // list's items start on line 3, at column 5) past the 64 files a study may read.
  std::string many = "name: m\ninclude:\n";
  for (int i = 0; i <= kMaxIncludedFiles; ++i) {
    const std::string leaf = "leaf" + std::to_string(i);
    Write(leaf + ".yaml", "name: " + leaf +
                              "\nbase: base.yaml\nparameter: vezin.aperture_mm\n"
                              "values: [30]\n");
    many += "  - " + leaf + ".yaml\n";
  }
  Write("many.yaml", many);
  const std::string cap = ErrorOfSweep("many.yaml");
  EXPECT_NE(cap.find("many.yaml:67:5: include: too many included files (value leaf64.yaml; "
                     "allowed: at most 64 files per study)"),
            std::string::npos)
      << cap;
}

// Issue 33 finding 7: a base or include that is no YAML mapping (any readable file) was
// echoed whole in the message, every line of it.
TEST_F(SweepFiles, ANonScenarioFileIsNamedNotEchoed) {
  Write("notes.txt",
        "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin\nsecret_token=abc123\n");
  Write("s.yaml", "name: s\nbase: notes.txt\nparameter: vezin.aperture_mm\nvalues: [30]\n");
  Write("study.yaml", "name: st\ninclude: [notes.txt]\n");
  // 81 bytes: the three lines of notes.txt, read by YAML as one folded text of 81 bytes.
  const std::string excerpt = " (value root:x:0:0:r...; allowed: a mapping with at least 'name')";
  EXPECT_EQ(ErrorOfSweep("s.yaml"), F("notes.txt") +
                                        ":1:1: not a scenario: the file is text of 81 bytes, not "
                                        "a mapping of keys" +
                                        excerpt);
  EXPECT_EQ(ErrorOfSweep("study.yaml"), F("notes.txt") +
                                            ":1:1: not a sweep or a study file: the file is text "
                                            "of 81 bytes, not a mapping of keys" +
                                            excerpt);
  Write("list.yaml", "- a\n- secret\n");
  Write("s.yaml", "name: s\nbase: list.yaml\nparameter: vezin.aperture_mm\nvalues: [30]\n");
  ExpectError(ErrorOfSweep("s.yaml"),
              F("list.yaml") +
                  ":1:1: not a scenario: the file is a YAML list, not a mapping of "
                  "keys (value <list>;");
}

// A grid (issue 27 item 4): `by:` names a second parameter and its values; every pair is
// a point, the first parameter's values outer; bad input is located at its key.
TEST_F(SweepFiles, AGridsSecondParameterIsCheckedLikeTheFirst) {
  const std::string head =
      "name: s\nbase: base.yaml\nparameter: vezin.delay_s\nvalues: [100, 130]\n";
  Write("g.yaml", head + "by: {parameter: belts.belt_2.speed_cm_per_s, values: [8, 10, 12]}\n");
  const std::vector<SweepSpec> grid = LoadSweeps(dir_ / "g.yaml");
  ASSERT_EQ(grid.size(), 1u);
  const SweepSpec& g = grid.front();
  ASSERT_TRUE(g.grid());
  ASSERT_EQ(g.PointCount(), 6u);  // 2 delays x 3 speeds
  // Row-major, the first parameter outer: point 4 is the second delay with the second speed.
  EXPECT_EQ(g.Value(4), 130.0);
  EXPECT_EQ(g.Value2(4), 10.0);
  EXPECT_EQ(g.Value(2), 100.0);
  EXPECT_EQ(g.Value2(2), 12.0);

  Write("g.yaml", head + "by: vezin.run_s\n");
  ExpectError(ErrorOfSweep("g.yaml"),
              F("g.yaml") + ":5:5: by: expected a mapping with parameter and values");
  Write("g.yaml", head + "by: {parameter: vezin.run_s}\n");
  ExpectError(ErrorOfSweep("g.yaml"), F("g.yaml") + ":5:5: by.values: required key is missing");
  Write("g.yaml", head + "by: {parameter: vezin.run_s, values: [100], step: 2}\n");
  ExpectError(ErrorOfSweep("g.yaml"), F("g.yaml") + ":5:45: by.step: unknown key");
  Write("g.yaml", head + "by: {parameter: vezin.delay, values: [100]}\n");
  ExpectError(ErrorOfSweep("g.yaml"),
              F("g.yaml") +
                  ":5:17: by.parameter: not a numeric scenario parameter (did you "
                  "mean 'vezin.delay_s'?)");
  Write("g.yaml", head + "by: {parameter: vezin.delay_s, values: [100]}\n");
  ExpectError(ErrorOfSweep("g.yaml"),
              F("g.yaml") + ":5:17: by.parameter: the sweep's parameter itself");
  Write("g.yaml", head + "by: {parameter: vezin.run_s, values: [100, 100]}\n");
  ExpectError(ErrorOfSweep("g.yaml"), F("g.yaml") + ":5:44: by.values: the value is listed twice");
  // Each value alone is fine against the base (delay 120 s, cut interval 600 s); the pair
  // delay 300 s with a 200 s interval is not, and the error says where.
  Write("g.yaml",
        "name: s\nbase: base.yaml\nparameter: vezin.delay_s\nvalues: [100, 300]\n"
        "by: {parameter: primary.cut_interval_s, values: [600, 200]}\n");
  ExpectError(ErrorOfSweep("g.yaml"), F("g.yaml") + ":4:");
  EXPECT_NE(ErrorOfSweep("g.yaml").find("the vezin delay is not shorter than the cut interval"),
            std::string::npos)
      << ErrorOfSweep("g.yaml");
}

}  // namespace
}  // namespace sampleline::scenarios
