#include "kernel/serial_vector_ops.h"

#include <nvector/nvector_serial.h>

#include <cmath>

namespace sampleline::kernel {
namespace {

// The special cases below are those of N_VLinearSum_Serial: each computes one fixed
// expression per element (a * x + y is not c * (x + y) in floating point), so the
// branch structure must be the library's for the results to be the same bits.

sunindextype Length(N_Vector v) { return NV_LENGTH_S(v); }
realtype* Data(N_Vector v) { return NV_DATA_S(v); }

void LinearSum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const sunindextype n = Length(x);
  const realtype* xd = Data(x);
  const realtype* yd = Data(y);
  realtype* zd = Data(z);
  // y <- a x + y and x <- b y + x (the library's axpy, with its own a = +-1 cases).
  auto axpy = [n](realtype c, const realtype* from, realtype* to) {
    if (c == 1.0) {
      for (sunindextype i = 0; i < n; ++i) to[i] += from[i];
    } else if (c == -1.0) {
      for (sunindextype i = 0; i < n; ++i) to[i] -= from[i];
    } else {
      for (sunindextype i = 0; i < n; ++i) to[i] += c * from[i];
    }
  };
  if (b == 1.0 && z == y) return axpy(a, xd, Data(y));
  if (a == 1.0 && z == x) return axpy(b, yd, Data(x));
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    const bool first = a == 1.0;  // x - y, else y - x
    const realtype* p = first ? xd : yd;
    const realtype* q = first ? yd : xd;
    for (sunindextype i = 0; i < n; ++i) zd[i] = p[i] - q[i];
    return;
  }
  if (a == 1.0 || b == 1.0) {  // c v + w with the other coefficient c
    const bool first = a == 1.0;
    const realtype c = first ? b : a;
    const realtype* v = first ? yd : xd;
    const realtype* w = first ? xd : yd;
    for (sunindextype i = 0; i < n; ++i) zd[i] = (c * v[i]) + w[i];
    return;
  }
  if (a == -1.0 || b == -1.0) {  // c v - w
    const bool first = a == -1.0;
    const realtype c = first ? b : a;
    const realtype* v = first ? yd : xd;
    const realtype* w = first ? xd : yd;
    for (sunindextype i = 0; i < n; ++i) zd[i] = (c * v[i]) - w[i];
    return;
  }
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
}

void Const(realtype c, N_Vector z) {
  const sunindextype n = Length(z);
  realtype* zd = Data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c;
}

void Scale(realtype c, N_Vector x, N_Vector z) {
  const sunindextype n = Length(x);
  const realtype* xd = Data(x);
  realtype* zd = Data(z);
  if (z == x) {
    for (sunindextype i = 0; i < n; ++i) zd[i] *= c;
  } else if (c == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i];
  } else if (c == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = -xd[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
  }
}

void Abs(N_Vector x, N_Vector z) {
  const sunindextype n = Length(x);
  const realtype* xd = Data(x);
  realtype* zd = Data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]);
}

// Division is correctly rounded at every vector width, so an AVX-512 clone (8 divisions an
// instruction where x86-64's SSE2 has 2) gives the default clone's bits; the loader picks it
// on a CPU that has it. Inv is the one operation here bound by arithmetic, not by the cache
// (the error weights' reciprocals, every step: 3 % of a pile trip before, 0.9 % after).
#if defined(__x86_64__)
#define SAMPLELINE_DIVISION_CLONES __attribute__((target_clones("avx512f", "default")))
#else
#define SAMPLELINE_DIVISION_CLONES
#endif

SAMPLELINE_DIVISION_CLONES void Inv(N_Vector x, N_Vector z) {
  const sunindextype n = Length(x);
  const realtype* xd = Data(x);
  realtype* zd = Data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void AddConst(N_Vector x, realtype b, N_Vector z) {
  const sunindextype n = Length(x);
  const realtype* xd = Data(x);
  realtype* zd = Data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

void Prod(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = Length(x);
  const realtype* xd = Data(x);
  const realtype* yd = Data(y);
  realtype* zd = Data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

// Sum of (x_i w_i)^2 from i = 0 up: one accumulator, in index order, as the library
// (no reassociation: the compiler may not split a floating-point sum without leave).
realtype WSqrSumLocal(N_Vector x, N_Vector w) {
  const sunindextype n = Length(x);
  const realtype* xd = Data(x);
  const realtype* wd = Data(w);
  realtype sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    const realtype p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

realtype WrmsNorm(N_Vector x, N_Vector w) {
  return std::sqrt(WSqrSumLocal(x, w) / static_cast<realtype>(Length(x)));
}

realtype MaxNorm(N_Vector x) {
  const sunindextype n = Length(x);
  const realtype* xd = Data(x);
  realtype max = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    if (std::fabs(xd[i]) > max) max = std::fabs(xd[i]);
  }
  return max;
}

}  // namespace

void UseCompiledSerialOps(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = LinearSum;
  ops->nvconst = Const;
  ops->nvprod = Prod;
  ops->nvscale = Scale;
  ops->nvabs = Abs;
  ops->nvinv = Inv;
  ops->nvaddconst = AddConst;
  ops->nvmaxnorm = MaxNorm;
  ops->nvmaxnormlocal = MaxNorm;
  ops->nvwrmsnorm = WrmsNorm;
  ops->nvwsqrsumlocal = WSqrSumLocal;
}

}  // namespace sampleline::kernel
