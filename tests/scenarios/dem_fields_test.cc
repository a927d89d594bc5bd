// The dem.* keys bind the engines' configuration structs directly (issue 26: no mirror of
// them in scenarios/). This test reads the structs' definitions from their headers, so a
// member added to dem::DemConfig (or to the LIGGGHTS engine's own settings) without a
// schema row, or a row whose member no engine reads, fails here without anyone updating
// a list of fields. What is deliberately not a key is listed below, each with why.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/schema.h"
#include "tests/scenarios/struct_fields.h"

namespace sampleline::scenarios {
namespace {

namespace fs = std::filesystem;
using struct_fields::BindingProblems;
using struct_fields::MemberPaths;
using struct_fields::ParseStructs;
using struct_fields::ReadsAsMember;
using struct_fields::ReadText;
using struct_fields::SourcesBelow;

// Members that are deliberately not scenario keys, and why.
const struct_fields::NotKeys& NotKeys() {
  static const struct_fields::NotKeys kNotKeys = {
      {"dem.parallel_min_pairs_per_thread", "a work-sharing threshold: same result either way"},
      {"dem.vtk_dir", "output, not physics: `run --vtk` sets it"},
      {"dem.vtk_every_steps", "output, not physics: the VTK frames' spacing"},
      {"dem.discharge.belt_speed_m_per_s",
       "the pass request's belt (belts.belt_2.speed, stations/vezin_pass.cc); a lab's default"},
      {"dem.discharge.belt_width_m",
       "the pass request's belt (belts.belt_2.width, stations/vezin_pass.cc); a lab's default"},
      {"liggghts.dem", "the scenario's dem.* (twin/dem_factory)"},
      {"liggghts.liggghts_program", "the program on PATH"},
      {"liggghts.mpirun_program", "the program on PATH"},
      {"liggghts.work_dir", "where a run writes (twin/dem_factory's work_dir)"},
      {"liggghts.keep_files", "compare-pass --keep-liggghts-files"},
      {"liggghts.time_step_s", "0: LIGGGHTS' own resolving step"},
      {"liggghts.slice_s", "compare-pass --liggghts-slice-s"},
      {"liggghts.max_wall_s", "a run's wall-clock cap, not physics"},
  };
  return kNotKeys;
}

struct Header {
  std::string root_struct;
  std::string prefix;  // the Scenario member holding it, with a dot
  std::string text;
};

std::vector<Header> EngineHeaders() {
  const fs::path src = SAMPLELINE_SOURCE_DIR;
  return {{"DemConfig", "dem.", ReadText(src / "dem/dem_config.h")},
          {"LiggghtsConfig", "liggghts.", ReadText(src / "dem/liggghts/liggghts_config.h")}};
}

// The dem.* and LIGGGHTS rows bind members of the engines' structs; the plant's rows are
// schema_keys_test.cc's.
bool IsEngineMember(const std::string& member) {
  return member.rfind("dem.", 0) == 0 || member.rfind("liggghts.", 0) == 0;
}

// What is wrong between the headers' members and the schema's rows (empty: nothing).
std::vector<std::string> FieldProblems(const std::vector<Header>& headers) {
  std::vector<std::string> members;
  for (const Header& h : headers) {
    const auto structs = ParseStructs(h.text);
    if (!structs.count(h.root_struct)) return {h.root_struct + " not found"};
    const std::vector<std::string> paths = MemberPaths(structs, h.root_struct, h.prefix);
    members.insert(members.end(), paths.begin(), paths.end());
  }
  struct_fields::Rows rows;
  for (const detail::Param& p : detail::Schema()) {
    if (IsEngineMember(p.member)) rows[p.member].push_back(p.key);
  }
  return BindingProblems(members, rows, NotKeys());
}

TEST(SchemaDemFields, EveryEngineMemberHasItsRow) {
  const auto problems = FieldProblems(EngineHeaders());
  for (const std::string& p : problems) ADD_FAILURE() << p;
}

TEST(SchemaDemFields, EveryDemKeyBindsAMember) {
  int keys = 0;
  for (const detail::Param& p : detail::Schema()) {
    if (p.key.rfind("dem.", 0) != 0) continue;
    ++keys;
    EXPECT_FALSE(p.member.empty()) << p.key << ": built without SAMPLELINE_MEMBER";
  }
  EXPECT_GT(keys, 30);
}

// The check sees what a header change does: a member added without a row fails it, one
// in a comment does not.
TEST(SchemaDemFields, AMemberWithoutARowIsFound) {
  std::vector<Header> headers = EngineHeaders();
  std::string& text = headers[0].text;
  const std::string anchor = "struct DemConfig {";
  const std::size_t at = text.find(anchor);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + anchor.size(),
              "\n  // double commented_out = 1.0;\n  /* int also_not = 2; */\n"
              "  double dummy_field_m = 0.5;\n");
  EXPECT_EQ(FieldProblems(headers),
            std::vector<std::string>{"dem.dummy_field_m has no schema row"});
  const std::string knobs = "struct ContactKnobs {";
  text.insert(text.find(knobs) + knobs.size(), "\n  bool nested_dummy = false;\n");
  EXPECT_EQ(FieldProblems(headers),
            (std::vector<std::string>{"dem.dummy_field_m has no schema row",
                                      "dem.knobs.nested_dummy has no schema row"}));
}

// Every member a row binds is read by an engine: its name appears as a member access in
// the engines' sources (dem/, the configuration headers aside).
TEST(SchemaDemFields, EveryBoundMemberHasAConsumer) {
  const std::string sources = SourcesBelow({fs::path(SAMPLELINE_SOURCE_DIR) / "dem"},
                                           {"dem_config.h", "liggghts_config.h"});
  int checked = 0;
  for (const detail::Param& p : detail::Schema()) {
    if (!IsEngineMember(p.member)) continue;
    const std::string leaf = p.member.substr(p.member.rfind('.') + 1);
    EXPECT_TRUE(ReadsAsMember(sources, leaf))
        << p.key << " binds " << p.member << ", which no engine source reads";
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

}  // namespace
}  // namespace sampleline::scenarios
