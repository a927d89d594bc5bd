#include "twin/cli/describe_command.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "plant_models/cutter_at_stream.h"
#include "scenarios/scenario.h"
#include "twin/cli/command_support.h"

namespace sampleline::twin {
namespace {

struct DescribeOptions {
  std::string file;  // "" : the defaults (the original plant, scenarios/cds_original.yaml)
  std::vector<std::string> sets;
};

int RunDescribe(const DescribeOptions& o) {
  std::cout << "Scenario parameters (plant units; SI inside the twin):\n\n";
  for (const auto& p : scenarios::DescribeParameters()) {
    std::cout << p.key << (p.required ? "  (required)" : "") << "\n    " << p.meaning
              << "\n    type " << p.type << (p.unit.empty() ? "" : ", unit " + p.unit)
              << ", default " << p.default_text << "\n    allowed: " << p.allowed << "\n";
  }
  // The cutters where they meet the stream: the figures that the aperture and speed keys
  // and their references (vezin.aperture_at, vezin.cutter_speed_at) give.
  plant::LineConfig line;
  std::string of = "the defaults (the original plant)";
  if (!o.file.empty() || !o.sets.empty()) {
    if (o.file.empty()) throw std::invalid_argument("describe: --set needs a scenario FILE");
    line = scenarios::LoadScenario(o.file, scenarios::ParseOverrides(o.sets)).line;
    of = o.file;
  }
  std::cout << "\nThe cutters where they meet the stream, for " << of << ":\n";
  for (const auto& l : plant::CutterAtStreamLines(line)) std::cout << "  " << l << "\n";
  return kExitOk;
}

}  // namespace

Command AddDescribeCommand(CLI::App& app) {
  auto o = std::make_shared<DescribeOptions>();
  auto* describe = app.add_subcommand(
      "describe",
      "List every scenario parameter with unit, default, range and meaning, then the cutters' "
      "openings and speeds at the stream's edges (of FILE, or of the defaults)");
  describe->add_option("FILE", o->file, "Scenario whose cutters to show (default: the defaults)")
      ->check(CLI::ExistingFile);
  describe->add_option("--set", o->sets, kSetHelp)->type_name("KEY=VALUE");
  return {describe, [o] { return RunDescribe(*o); }};
}

}  // namespace sampleline::twin
