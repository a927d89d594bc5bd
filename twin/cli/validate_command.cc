#include "twin/cli/validate_command.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "twin/cli/command_support.h"
#include "twin/run_budget.h"

namespace sampleline::twin {
namespace {

struct ValidateOptions {
  std::string file;
  std::vector<std::string> sets;
  RunCaps caps;
};

int RunValidate(const ValidateOptions& o) {
  // A sweep file has a base or an include; anything else is a scenario.
  if (scenarios::IsSweepFile(o.file)) {
    const auto specs = scenarios::LoadSweeps(o.file, scenarios::ParseOverrides(o.sets));
    for (const auto& spec : specs) CheckSweepBudget(spec, o.caps);
    std::cout << o.file << ": valid sweep file (" << specs.size() << " sweep(s))\n";
  } else {
    const auto sc = scenarios::LoadScenario(o.file, scenarios::ParseOverrides(o.sets));
    CheckRunBudget(sc, o.caps);
    std::cout << o.file << ": valid scenario '" << sc.line.name << "'\n";
  }
  return kExitOk;
}

}  // namespace

Command AddValidateCommand(CLI::App& app) {
  auto o = std::make_shared<ValidateOptions>();
  auto* validate =
      app.add_subcommand("validate", "Check a scenario or sweep file against the schema");
  validate->add_option("FILE", o->file, "Scenario or sweep file")
      ->required()
      ->check(CLI::ExistingFile);
  validate->add_option("--set", o->sets, kSetHelp)->type_name("KEY=VALUE");
  AddCapOptions(validate, &o->caps);
  return {validate, [o] { return RunValidate(*o); }};
}

}  // namespace sampleline::twin
