#pragma once

// The program's version: the project version and, in a git checkout, `git describe` of
// the source at build time ("0.1.0+54a5f50-dirty"). Printed by --version and written into
// results.json and the report, so a result names the program that produced it.

namespace sampleline::twin {

const char* ProgramVersion();

}  // namespace sampleline::twin
