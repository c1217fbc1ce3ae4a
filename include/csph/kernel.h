/* Smoothing kernels in 2-D (planar x-y or the r-z half-plane).
   W(q; h) = sigma / h^2 * w(q), q = |x_a - x_b| / h, support q < 2.
   The pair loop needs dW/dq (the talk's W'_ab), so grad_a W_ab = (W'_ab / h_ab) e_ab. */
#ifndef CSPH_KERNEL_H
#define CSPH_KERNEL_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef enum { CSPH_KERNEL_CUBIC = 0, CSPH_KERNEL_WENDLAND2 = 1 } CsphKernelType;

typedef struct {
  const char    *name;
  CsphKernelType type;
  PetscReal      sigma;   /* 2-D normalisation for h = 1 */
  PetscReal      support; /* in units of h */
} CsphKernel;

PETSC_EXTERN PetscErrorCode CsphKernelFromName(const char *name, CsphKernel *k);
PETSC_EXTERN const char    *CsphKernelNames[];

/* Cubic B-spline (Monaghan & Lattanzio 1985), sigma = 10/(7 pi). */
static inline PetscReal CsphCubicW(PetscReal q)
{
  if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
  if (q < 2.0) { PetscReal t = 2.0 - q; return 0.25 * t * t * t; }
  return 0.0;
}
static inline PetscReal CsphCubicdW(PetscReal q)
{
  if (q < 1.0) return q * (-3.0 + 2.25 * q);
  if (q < 2.0) { PetscReal t = 2.0 - q; return -0.75 * t * t; }
  return 0.0;
}
/* Wendland C2 (Wendland 1995; Dehnen & Aly 2012) with support 2h, sigma = 7/(4 pi). */
static inline PetscReal CsphWendland2W(PetscReal q)
{
  if (q >= 2.0) return 0.0;
  PetscReal t = 1.0 - 0.5 * q, t2 = t * t;
  return t2 * t2 * (2.0 * q + 1.0);
}
static inline PetscReal CsphWendland2dW(PetscReal q)
{
  if (q >= 2.0) return 0.0;
  PetscReal t = 1.0 - 0.5 * q;
  return -5.0 * q * t * t * t;
}
/* dW/dq (without sigma / h^2) of kernel type kt; the one place the pair passes dispatch on it */
static inline PetscReal CsphKerneldWq(CsphKernelType kt, PetscReal q)
{
  switch (kt) {
  case CSPH_KERNEL_WENDLAND2: return CsphWendland2dW(q);
  default: return CsphCubicdW(q);
  }
}
/* q where |dW/dq| is largest: 2/3 for the cubic spline, 1/2 for Wendland C2 */
static inline PetscReal CsphKernelQPeak(CsphKernelType kt) { return kt == CSPH_KERNEL_WENDLAND2 ? 0.5 : 2.0 / 3.0; }
static inline PetscReal CsphKernelW(const CsphKernel *k, PetscReal q, PetscReal h)
{
  PetscReal w = k->type == CSPH_KERNEL_WENDLAND2 ? CsphWendland2W(q) : CsphCubicW(q);
  return k->sigma * w / (h * h);
}
static inline PetscReal CsphKerneldW(const CsphKernel *k, PetscReal q, PetscReal h) { return k->sigma * CsphKerneldWq(k->type, q) / (h * h); }

#ifdef __cplusplus
}
#endif
#endif
