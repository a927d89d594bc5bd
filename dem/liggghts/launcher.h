#pragma once

// How a LIGGGHTS script is started: `liggghts` alone for one rank, `mpirun -np N` for more
// (docs/platform-notes.md). Output goes line-buffered to the log (`stdbuf -oL`): LIGGGHTS ends
// with MPI_Abort on an error, which loses a block-buffered stdout, and with it the message.
// As root, Open MPI refuses to start unless OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM) are set: the
// launcher sets them, so users need not.

#include <filesystem>
#include <string>

#include "dem/liggghts/child_process.h"
#include "dem/liggghts/liggghts_config.h"

namespace sampleline::dem::liggghts {

/// The child process that runs `script` (a file in `dir`) with its output in `log`.
ChildOptions LiggghtsCommand(const LiggghtsConfig& config, const std::filesystem::path& script,
                             const std::filesystem::path& dir, const std::filesystem::path& log);

/// Runs it; on failure throws std::runtime_error "<what>: LIGGGHTS <outcome>: <its ERROR
/// line>; log: <path>", the log kept.
void RunLiggghts(const LiggghtsConfig& config, const std::filesystem::path& script,
                 const std::filesystem::path& dir, const std::string& what);

/// The first line of a LIGGGHTS log that starts with "ERROR" (empty: none), at most 300
/// characters; the log is read in bounded lines.
std::string FirstErrorLine(const std::filesystem::path& log);

/// True if the log has a line equal to `marker`.
bool LogHasLine(const std::filesystem::path& log, const std::string& marker);

}  // namespace sampleline::dem::liggghts
