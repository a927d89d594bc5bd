#pragma once

// The `compare-pass` subcommand's flags (twin/cli/compare_pass_command.h); for main.cc only.

#include <CLI/CLI.hpp>

#include "twin/cli/compare_pass_command.h"

namespace sampleline::twin {

inline CLI::App* AddComparePassCommand(CLI::App& app, ComparePassOptions* o) {
  auto* c = app.add_subcommand(
      "compare-pass", "The same cutter passes in Bullet and in LIGGGHTS, compared per class");
  c->add_option("FILE", o->scenario, "Scenario whose vezin, stream and material the passes use")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  c->add_option("--draws", o->draws,
                "Draws of the stream per pass and engine (2+; 1 with --primary)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  c->add_option("--seed", o->seed, "Base seed (draw i: ReplicateSeed(seed, i))")
      ->capture_default_str();
  c->add_option("--flow-kg-per-s", o->flow_kg_per_s, "Mass flow of the falling stream")
      ->capture_default_str()
      ->check(CLI::Range(1e-4, 100.0));
  c->add_option("--out", o->out_dir, "Output folder")->capture_default_str();
  c->add_option("--liggghts-ranks", o->liggghts_ranks, "MPI ranks of LIGGGHTS (mpirun -np N)")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  c->add_flag("--reference-only", o->reference_only, "Only the scenario's own pass");
  c->add_flag("--primary", o->primary,
              "The primary cutter's pass across the whole feed stream instead (study scale)");
  c->add_option("--liggghts-slice-s", o->liggghts_slice_s,
                "LIGGGHTS slice: particles enter and the state is written this often (s)")
      ->capture_default_str()
      ->check(CLI::Range(1e-5, 0.05));
  c->add_flag("--keep-liggghts-files", o->keep_liggghts_files,
              "Keep each LIGGGHTS pass's script, meshes, dump and log under OUT/liggghts");
  c->add_option("--set", o->sets, "KEY=VALUE on the scenario")->type_name("KEY=VALUE");
  return c;
}

}  // namespace sampleline::twin
