#pragma once

// Compiled replacements for the hot operations of SUNDIALS' serial N_Vector.
//
// Why: the Debian build of SUNDIALS 6.4.1 (libsundials-dev, the package setup.sh
// installs) is compiled without optimisation: every vector element goes through the
// stack (about 20 instructions per element where an optimised loop needs 2 to 5). The
// pile segregation ODE has 2,000 states, so CVODE's vector operations were half of a
// geometric run's time (docs/performance.md).
//
// The replacements compute exactly what the library computes, element by element in the
// same expression, and the reductions (weighted sums of squares) in the same order, so
// the results are bit-identical (tests/kernel/serial_vector_ops_test.cc compares every
// operation and coefficient special case against the library's own). The file is
// compiled with -ffp-contract=off so that no multiply-add is ever fused.

struct _generic_N_Vector;

namespace sampleline::kernel {

/// Replaces the standard operations of a serial N_Vector (made by N_VMake_Serial or
/// N_VNew_Serial) with the compiled ones; clones (CVODE's work vectors) inherit them.
void UseCompiledSerialOps(_generic_N_Vector* v);

}  // namespace sampleline::kernel
