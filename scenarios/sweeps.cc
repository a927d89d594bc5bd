// Sweep and study files (docs/scenarios.md, "Sweeps"): a sweep's base scenario gets the
// sweep's own keys (pass_model, cycles), then the --set overrides, then the cross-field
// checks; every value is checked against the schema before any point runs, located at
// the value. Includes are capped in depth, files and sweeps (input_caps.h).

#include <algorithm>
#include <filesystem>

#include "scenarios/loader.h"
#include "scenarios/reader.h"
#include "scenarios/scenario.h"
#include "scenarios/schema.h"

namespace sampleline::scenarios {
namespace {

using detail::Context;
using detail::Scalar;

struct Budget {
  int files = 0;  // files read through include:
};

// The swept key at `node`: a numeric schema parameter, else an error with a suggestion.
const detail::Param& SweptParameter(const Context& ctx, const YAML::Node& node,
                                    const std::string& key) {
  const std::string name = node.IsScalar() ? node.Scalar() : "";
  const detail::Param* p = detail::FindParam(name);
  if (!p || p->type == detail::Type::kText || p->type == detail::Type::kBoolean) {
    std::vector<std::string> numeric;
    for (const detail::Param& q : detail::Schema()) {
      if (q.type == detail::Type::kNumber || q.type == detail::Type::kInteger)
        numeric.push_back(q.key);
    }
    const std::string hint = detail::Suggest(name, numeric);
    ctx.Fail(node, key, Scalar(node),
             hint.empty() ? "not a numeric scenario parameter"
                          : "not a numeric scenario parameter (did you mean '" + hint + "'?)",
             "a numeric key listed by 'sampleline describe'");
  }
  return *p;
}

// The values at `node` of parameter `p`: every value against the schema and the
// cross-field checks, before any run; a value listed twice would be one point under two
// names (and one folder).
std::vector<double> SweptValues(const Context& ctx, const YAML::Node& values,
                                const detail::Param& p, const Scenario& base,
                                const std::string& key) {
  if (!values.IsSequence() || values.size() == 0)
    ctx.Fail(values, key, Scalar(values), "expected a non-empty list of numbers",
             "numbers in the parameter's unit");
  if (values.size() > kMaxSweepValues)
    ctx.Fail(values, key, std::to_string(values.size()) + " values", "too many values",
             "at most " + std::to_string(kMaxSweepValues));
  std::vector<double> out;
  for (const auto& v : values) {
    Scenario probe = base;
    detail::ApplyParam(ctx, v, p, probe);
    ValidateScenario(probe);
    const double value = detail::ReadNumber(ctx, v, p.key, "");
    if (std::find(out.begin(), out.end(), value) != out.end())
      ctx.Fail(v, key, Scalar(v), "the value is listed twice", "each value once");
    out.push_back(value);
  }
  return out;
}

SweepSpec LoadOneSweep(const Context& ctx, const YAML::Node& root,
                       const std::filesystem::path& path, const std::vector<Override>& overrides) {
  detail::CheckKeys(ctx, root, "",
                    {"name", "description", "base", "parameter", "values", "replicates", "seed",
                     "pass_model", "cycles", "by"});
  for (const char* req : {"name", "base", "parameter", "values"}) {
    if (!root[req])
      throw ScenarioError(ctx.file, 1, 1, req, "<missing>", "required key is missing",
                          "see docs/scenarios.md");
  }
  SweepSpec spec;
  spec.source = ctx.file;
  {
    // The sweep's name is a folder below --out, like a scenario's.
    Scenario named;
    detail::ApplyParam(ctx, root["name"], *detail::FindParam("name"), named);
    spec.name = named.line.name;
  }
  const YAML::Node base = root["base"];
  if (!base.IsScalar())
    ctx.Fail(base, "base", Scalar(base), "expected a file name",
             "a scenario file, relative to the sweep file");
  const auto base_path = path.parent_path() / base.Scalar();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(base_path, ec))
    ctx.Fail(base, "base", Scalar(base), "no such file",
             "a scenario file, relative to the sweep file");
  spec.base = detail::ParseUnvalidated(detail::ReadFile(base_path), base_path.string());
  // The sweep's own settings of the base, located in the sweep file.
  for (const char* key : {"pass_model", "cycles"}) {
    if (root[key]) detail::ApplyParam(ctx, root[key], *detail::FindParam(key), spec.base);
  }
  detail::Finish(spec.base, overrides);

  if (root["replicates"]) {
    spec.replicates = static_cast<int>(detail::ReadInRange(
        ctx, root["replicates"], "replicates", 1, 1000, true, "a whole number >= 1 and <= 1000"));
  }
  if (root["seed"]) {
    spec.seed = detail::ReadUnsigned(ctx, root["seed"], "seed", "a whole number from 0 to 2^64-1",
                                     UINT64_MAX);
  }

  const detail::Param& p = SweptParameter(ctx, root["parameter"], "parameter");
  spec.parameter = p.key;
  spec.values = SweptValues(ctx, root["values"], p, spec.base, "values");
  if (root["by"]) {
    // A grid: the second parameter and its values, in a mapping of their own.
    const YAML::Node by = root["by"];
    if (!by.IsMap())
      ctx.Fail(by, "by", Scalar(by), "expected a mapping with parameter and values",
               "by: {parameter: KEY, values: [...]}");
    detail::CheckKeys(ctx, by, "by", {"parameter", "values"});
    for (const char* req : {"parameter", "values"}) {
      if (!by[req])
        ctx.Fail(by, std::string("by.") + req, "<missing>", "required key is missing",
                 "by: {parameter: KEY, values: [...]}");
    }
    const detail::Param& p2 = SweptParameter(ctx, by["parameter"], "by.parameter");
    if (p2.key == spec.parameter)
      ctx.Fail(by["parameter"], "by.parameter", p2.key, "the sweep's parameter itself",
               "a second numeric key, other than " + spec.parameter);
    spec.parameter_2 = p2.key;
    spec.values_2 = SweptValues(ctx, by["values"], p2, spec.base, "by.values");
    if (spec.PointCount() > kMaxSweepValues)
      ctx.Fail(by["values"], "by.values",
               std::to_string(spec.values.size()) + " x " + std::to_string(spec.values_2.size()) +
                   " points",
               "too many points", "at most " + std::to_string(kMaxSweepValues) + " in a grid");
    // Every pair against the cross-field checks: a value fine alone can clash with the
    // other parameter's (a delay and a run time past the cut interval).
    for (const auto& a : root["values"]) {
      for (const auto& b : by["values"]) {
        Scenario probe = spec.base;
        detail::ApplyParam(ctx, a, p, probe);
        detail::ApplyParam(ctx, b, p2, probe);
        ValidateScenario(probe);
      }
    }
  }
  return spec;
}

std::vector<SweepSpec> LoadSweepFile(const std::filesystem::path& path, int depth, Budget& budget,
                                     const std::vector<Override>& overrides) {
  const Context ctx{path.string()};
  const YAML::Node root = detail::ParseYaml(detail::ReadFile(path), ctx);
  if (!root || root.IsNull())
    throw ScenarioError(ctx.file, 0, 0, "", "", "the file is empty", "a sweep or a study file");
  if (!root.IsMap()) detail::FailNotAMapping(ctx, root, "a sweep or a study file");
  if (!root["include"]) return {LoadOneSweep(ctx, root, path, overrides)};

  detail::CheckKeys(ctx, root, "", {"name", "description", "include"});
  const YAML::Node inc = root["include"];
  if (depth >= kMaxIncludeDepth)
    ctx.Fail(inc, "include", "", "includes nest too deep",
             "at most " + std::to_string(kMaxIncludeDepth) + " levels of study files");
  if (!inc.IsSequence() || inc.size() == 0)
    ctx.Fail(inc, "include", Scalar(inc), "expected a non-empty list of files", "sweep files");
  std::vector<SweepSpec> out;
  for (const auto& item : inc) {
    if (!item.IsScalar())
      ctx.Fail(item, "include", Scalar(item), "expected a file name", "sweep files");
    if (++budget.files > kMaxIncludedFiles)
      ctx.Fail(item, "include", Scalar(item), "too many included files",
               "at most " + std::to_string(kMaxIncludedFiles) + " files per study");
    const auto sub = path.parent_path() / item.Scalar();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(sub, ec))
      ctx.Fail(item, "include", Scalar(item), "no such file", "sweep files next to " + ctx.file);
    auto more = LoadSweepFile(sub, depth + 1, budget, overrides);
    // A sweep's name is its folder below --out: two of one name would share their points.
    for (const SweepSpec& added : more) {
      for (const SweepSpec& earlier : out) {
        if (earlier.name == added.name)
          ctx.Fail(item, "include", Scalar(item),
                   "sweep name '" + added.name + "' is already used by " +
                       std::filesystem::path(earlier.source).filename().string(),
                   "sweeps of distinct names (their folders below --out)");
      }
    }
    out.insert(out.end(), more.begin(), more.end());
    if (out.size() > kMaxSweeps)
      ctx.Fail(item, "include", Scalar(item), "too many sweeps",
               "at most " + std::to_string(kMaxSweeps) + " sweeps per study");
  }
  return out;
}

}  // namespace

std::vector<SweepSpec> LoadSweeps(const std::filesystem::path& path,
                                  const std::vector<Override>& overrides) {
  Budget budget;
  return LoadSweepFile(path, 0, budget, overrides);
}

}  // namespace sampleline::scenarios
