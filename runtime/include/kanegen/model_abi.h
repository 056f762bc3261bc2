/* kanegen generated-model interface (C ABI, stable).
 *
 * Every model that kanegen generates defines one `kanegen_model_abi` describing it and the
 * functions that evaluate it, in the mass-matrix form of PyDy:
 *
 *     M(q, p) u' = F(t, q, u, r, p)        q' = G(q, u, t, p)
 *
 * q (nq) generalised coordinates, u (nu) generalised speeds, r (nr) specified inputs,
 * p (np) parameters, y (ny) named outputs. Matrices are row-major, rows and columns in u order.
 * No function allocates, throws or keeps state; all are safe to call from several threads.
 *
 * This header is part of the runtime (permissive licence, see runtime/LICENSE): generated code
 * includes only this header and <cmath>.
 */
#ifndef KANEGEN_MODEL_ABI_H
#define KANEGEN_MODEL_ABI_H

#ifdef __cplusplus
extern "C" {
#endif

#define KANEGEN_MODEL_ABI_VERSION 3

/* a named subset of the outputs, evaluated alone with only the work it needs (model file
 * [[output_group]]): y_group[k] = y[outputs[k]] for k < n, same arguments as `outputs` */
typedef struct kanegen_output_group {
  const char* name;
  int n;
  const int* outputs; /* (n) indices into the model's outputs */
  void (*evaluate)(double t, const double* q, const double* u, const double* udot, const double* r,
                   const double* p, double* y_group);
  /* dy_group/dq (n*nq) and dy_group/du (n*nu), row-major; null when an output of the group reads
   * u' or r */
  void (*jacobian)(double t, const double* q, const double* u, const double* p, double* dy_dq, double* dy_du);
} kanegen_output_group;

typedef struct kanegen_model_abi {
  int abi_version;          /* KANEGEN_MODEL_ABI_VERSION */
  const char* name;         /* model name (C identifier) */
  const char* source;       /* model file it was generated from */
  const char* source_hash;  /* hash of the generated source text, for caches */

  int nq, nu, nr, np, ny;
  const char* const* q_names;          /* (nq) */
  const char* const* u_names;          /* (nu) */
  const char* const* input_names;      /* (nr) */
  const char* const* parameter_names;  /* (np) */
  const char* const* parameter_units;  /* (np) text */
  const double* parameter_defaults;    /* (np) */
  const char* const* output_names;     /* (ny) */
  const double* q_initial;             /* (nq) initial values from the model file */
  const double* u_initial;             /* (nu) */
  int outputs_need_udot;               /* 1 when some output depends on u' */

  /* M (nu*nu) and F (nu) at (t, q (nq), u (nu), r (nr), p (np)); M and F share work */
  void (*mass_matrix_forcing)(double t, const double* q, const double* u, const double* r,
                              const double* p, double* M, double* F);
  /* M (nu*nu) only */
  void (*mass_matrix)(double t, const double* q, const double* p, double* M);
  /* qdot (nq) = G(q, u, t, p) */
  void (*kinematics)(double t, const double* q, const double* u, const double* p, double* qdot);
  /* y (ny) at (t, q, u, udot (nu), r, p) */
  void (*outputs)(double t, const double* q, const double* u, const double* udot,
                  const double* r, const double* p, double* y);
  /* solve M x = b for x (nu), b given in x, by a Cholesky factorisation unrolled for this model's
   * structural non-zeros (branch-induced sparsity); M (nu*nu) is read only. Returns 0, or 1 when
   * M is not positive definite (x is then unspecified). May be null. */
  int (*solve_mass_matrix)(const double* M, double* x);

  /* output groups */
  int n_output_groups;
  const kanegen_output_group* output_groups; /* (n_output_groups), null when none */

  /* first derivatives, for an implicit integrator's Jacobian. With R = F - M(q) udot:
   * dR/dq (nu*nq) at the given udot (nu), dF/du (nu*nu), dF/dr (nu*nr); at udot = M^-1 F,
   * du'/dq = M^-1 dR/dq, du'/du = M^-1 dF/du, du'/dr = M^-1 dF/dr. Row-major. */
  void (*forcing_jacobian)(double t, const double* q, const double* u, const double* udot, const double* r,
                           const double* p, double* dR_dq, double* dF_du, double* dF_dr);
  /* dG/dq (nq*nq), dG/du (nq*nu), row-major */
  void (*kinematics_jacobian)(double t, const double* q, const double* u, const double* p, double* dG_dq,
                              double* dG_du);
} kanegen_model_abi;

/* every generated shared object exports this symbol, returning its static description */
typedef const kanegen_model_abi* (*kanegen_model_entry_fn)(void);
#define KANEGEN_MODEL_ENTRY_SYMBOL "kanegen_model"

#ifdef __cplusplus
}
#endif
#endif
