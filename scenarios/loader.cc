#include "scenarios/loader.h"

#include "scenarios/lists.h"
#include "scenarios/reader.h"
#include "scenarios/scenario_error.h"
#include "scenarios/schema.h"
#include "scenarios/validate.h"

namespace sampleline::scenarios::detail {

namespace {

std::vector<std::string> AllKeys() {
  std::vector<std::string> keys;
  for (const Param& p : Schema()) keys.push_back(p.key);
  for (const auto& i : ListInfos()) keys.push_back(i.key);
  return keys;
}

[[noreturn]] void FailRetired(const Context& ctx, const YAML::Node& at, const RetiredKey& r) {
  ctx.Fail(at, r.key, "", r.reason,
           r.instead.empty() ? "remove the key" : "write " + r.instead + " instead");
}

// One key of the file (or of a --set flag) with its value.
void ApplyKey(const Context& ctx, const YAML::Node& key_node, const std::string& key,
              const YAML::Node& value, Scenario& sc);

void Walk(const Context& ctx, const YAML::Node& map, const std::string& prefix, Scenario& sc) {
  for (const auto& kv : map) {
    const std::string key = prefix + kv.first.Scalar();
    if (FindParam(key) || FindRetired(key) || key == "material.classes" || key == "feed.feeders" ||
        key == "faults") {
      ApplyKey(ctx, kv.first, key, kv.second, sc);
    } else if (!ChildKeys(key + ".").empty()) {
      if (!kv.second.IsMap()) {
        std::string keys;
        for (const auto& k : ChildKeys(key + ".")) keys += " " + k;
        ctx.Fail(kv.second, key, Scalar(kv.second), "expected a mapping of keys", "keys:" + keys);
      }
      Walk(ctx, kv.second, key + ".", sc);
    } else {
      // Unknown: the earlier keys of this mapping are all known, so this is the first.
      CheckKeys(ctx, map, prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1),
                ChildKeys(prefix));
    }
  }
}

void ApplyKey(const Context& ctx, const YAML::Node& key_node, const std::string& key,
              const YAML::Node& value, Scenario& sc) {
  if (const RetiredKey* r = FindRetired(key)) FailRetired(ctx, key_node, *r);
  if (const Param* p = FindParam(key)) {
    ApplyParam(ctx, value, *p, sc);
  } else if (key == "material.classes") {
    ParseClasses(ctx, value, sc);
  } else if (key == "feed.feeders") {
    ParseFeeders(ctx, value, sc);
  } else if (key == "faults") {
    ParseFaults(ctx, value, sc);
  } else {
    const std::string hint = Suggest(key, AllKeys());
    ctx.Fail(key_node, key, key,
             hint.empty() ? "unknown key" : "unknown key (did you mean '" + hint + "'?)",
             "a key listed by 'sampleline describe'");
  }
}

void ApplyOverride(const Override& o, Scenario& sc) {
  const Context ctx{o.origin, /*has_lines=*/false};
  const YAML::Node value = ParseYaml(o.value, ctx);
  if (!value || value.IsNull()) ctx.Fail(value, o.key, "<empty>", "has no value", "a value");
  // A section takes a mapping of its keys: --set 'vezin={aperture_mm: 45, delay_s: 100}'.
  if (!FindParam(o.key) && !ChildKeys(o.key + ".").empty() && value.IsMap()) {
    Walk(ctx, value, o.key + ".", sc);
    return;
  }
  ApplyKey(ctx, YAML::Node(), o.key, value, sc);
}

}  // namespace

Scenario ParseUnvalidated(const std::string& text, const std::string& file) {
  const Context ctx{file};
  const YAML::Node root = ParseYaml(text, ctx);
  if (!root || root.IsNull())
    throw ScenarioError(file, 0, 0, "", "", "the file is empty", "a mapping with at least 'name'");
  if (!root.IsMap()) FailNotAMapping(ctx, root, "a scenario");
  Scenario sc;
  sc.source = file;
  try {
    Walk(ctx, root, "", sc);
  } catch (const YAML::Exception& e) {
    // The tree was checked before the walk; this maps whatever yaml-cpp still throws.
    throw ScenarioError(file, e.mark.line + 1, e.mark.column + 1, "", "", e.msg, "valid YAML");
  }
  return sc;
}

void Finish(Scenario& sc, const std::vector<Override>& overrides) {
  for (const Override& o : overrides) ApplyOverride(o, sc);
  for (const Param& p : Schema()) {
    if (p.required && !sc.where.count(p.key)) {
      throw ScenarioError(sc.source, 1, 1, p.key, "<missing>", "required key is missing",
                          AllowedText(p));
    }
  }
  ValidateScenario(sc);
}

}  // namespace sampleline::scenarios::detail
