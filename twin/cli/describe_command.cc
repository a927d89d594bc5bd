#include "twin/cli/describe_command.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "scenarios/scenario.h"
#include "twin/cli/command_support.h"

namespace sampleline::twin {
namespace {

int RunDescribe() {
  std::cout << "Scenario parameters (plant units; SI inside the twin):\n\n";
  for (const auto& p : scenarios::DescribeParameters()) {
    std::cout << p.key << (p.required ? "  (required)" : "") << "\n    " << p.meaning
              << "\n    type " << p.type << (p.unit.empty() ? "" : ", unit " + p.unit)
              << ", default " << p.default_text << "\n    allowed: " << p.allowed << "\n";
  }
  return kExitOk;
}

}  // namespace

Command AddDescribeCommand(CLI::App& app) {
  return {app.add_subcommand("describe",
                             "List every scenario parameter with unit, default, range and meaning"),
          RunDescribe};
}

}  // namespace sampleline::twin
