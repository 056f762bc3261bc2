// kanegen runtime: compiled serial N_Vector operations (serial_vector_ops.h)
#include "serial_vector_ops.h"

#include <cmath>

namespace kanegen::detail {
namespace {

sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }
double* data(N_Vector v) { return NV_DATA_S(v); }

// y <- a x + y
void axpy(double a, N_Vector x, N_Vector y) {
  const double* xd = data(x);
  double* yd = data(y);
  const sunindextype n = length(x);
  if (a == 1.0) {
    for (sunindextype i = 0; i < n; ++i) yd[i] += xd[i];
  } else if (a == -1.0) {
    for (sunindextype i = 0; i < n; ++i) yd[i] -= xd[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) yd[i] += a * xd[i];
  }
}

// z = f(x_i, y_i) elementwise
template <class F>
void each(N_Vector x, N_Vector y, N_Vector z, F f) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  const sunindextype n = length(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = f(xd[i], yd[i]);
}

template <class F>
void each(N_Vector x, N_Vector z, F f) {
  const double* xd = data(x);
  double* zd = data(z);
  const sunindextype n = length(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = f(xd[i]);
}

// SUNDIALS' case analysis of z = a x + b y, each case's own arithmetic
void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  if (b == 1.0 && z == y) return axpy(a, x, y);
  if (a == 1.0 && z == x) return axpy(b, y, x);
  if (a == 1.0 && b == 1.0) return each(x, y, z, [](double p, double q) { return p + q; });
  if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    const bool first = a == 1.0;  // z = v2 - v1
    return each(first ? x : y, first ? y : x, z, [](double p, double q) { return p - q; });
  }
  if (a == 1.0 || b == 1.0) {  // z = c v1 + v2
    const bool first = a == 1.0;
    const double c = first ? b : a;
    return each(first ? y : x, first ? x : y, z, [c](double p, double q) { return c * p + q; });
  }
  if (a == -1.0 || b == -1.0) {  // z = c v1 - v2
    const bool first = a == -1.0;
    const double c = first ? b : a;
    return each(first ? y : x, first ? x : y, z, [c](double p, double q) { return c * p - q; });
  }
  if (a == b) return each(x, y, z, [a](double p, double q) { return a * (p + q); });
  if (a == -b) return each(x, y, z, [a](double p, double q) { return a * (p - q); });
  each(x, y, z, [a, b](double p, double q) { return a * p + b * q; });
}

void constant(double c, N_Vector z) {
  double* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = c;
}

void scale(double c, N_Vector x, N_Vector z) {
  if (z == x) {
    double* xd = data(x);
    for (sunindextype i = 0, n = length(x); i < n; ++i) xd[i] *= c;
  } else if (c == 1.0) {
    each(x, z, [](double p) { return p; });
  } else if (c == -1.0) {
    each(x, z, [](double p) { return -p; });
  } else {
    each(x, z, [c](double p) { return c * p; });
  }
}

double weighted_square_sum(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

double weighted_square_sum_masked(N_Vector x, N_Vector w, N_Vector id) {
  const double *xd = data(x), *wd = data(w), *idd = data(id);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    if (idd[i] > 0.0) {
      const double p = xd[i] * wd[i];
      sum += p * p;
    }
  }
  return sum;
}

double wrms_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w) / length(x)); }
double wrms_norm_masked(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_masked(x, w, id) / length(x));
}

double dot(N_Vector x, N_Vector y) {
  const double *xd = data(x), *yd = data(y);
  double sum = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}

double max_norm(N_Vector x) {
  const double* xd = data(x);
  double m = 0.0;
  for (sunindextype i = 0, n = length(x); i < n; ++i)
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  return m;
}

double minimum(N_Vector x) {
  const double* xd = data(x);
  double m = xd[0];
  for (sunindextype i = 1, n = length(x); i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}

void compare(double c, N_Vector x, N_Vector z) {
  each(x, z, [c](double p) { return std::fabs(p) >= c ? 1.0 : 0.0; });
}

sunbooleantype inverse_test(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  sunbooleantype no_zero = SUNTRUE;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    if (xd[i] == 0.0)
      no_zero = SUNFALSE;
    else
      zd[i] = 1.0 / xd[i];
  }
  return no_zero;
}

}  // namespace

void use_compiled_serial_ops(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = [](N_Vector x, N_Vector y, N_Vector z) { each(x, y, z, [](double p, double q) { return p * q; }); };
  o->nvdiv = [](N_Vector x, N_Vector y, N_Vector z) { each(x, y, z, [](double p, double q) { return p / q; }); };
  o->nvscale = scale;
  o->nvabs = [](N_Vector x, N_Vector z) { each(x, z, [](double p) { return std::fabs(p); }); };
  o->nvinv = [](N_Vector x, N_Vector z) { each(x, z, [](double p) { return 1.0 / p; }); };
  o->nvaddconst = [](N_Vector x, double b, N_Vector z) { each(x, z, [b](double p) { return p + b; }); };
  o->nvdotprod = dot;
  o->nvmaxnorm = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_masked;
  o->nvmin = minimum;
  o->nvcompare = compare;
  o->nvinvtest = inverse_test;
  o->nvdotprodlocal = dot;
  o->nvmaxnormlocal = max_norm;
  o->nvminlocal = minimum;
  o->nvinvtestlocal = inverse_test;
  o->nvwsqrsumlocal = weighted_square_sum;
  o->nvwsqrsummasklocal = weighted_square_sum_masked;
}

}  // namespace kanegen::detail
