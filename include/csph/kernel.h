/* Smoothing kernels in CSPH_DIM dimensions (2-D: planar x-y or the r-z half-plane).
   W(q; h) = sigma / h^DIM * w(q), q = |x_a - x_b| / h, support q < 2.
   The pair loop needs dW/dq (the talk's W'_ab), so grad_a W_ab = (W'_ab / h_ab) e_ab. */
#ifndef CSPH_KERNEL_H
#define CSPH_KERNEL_H
#include <csph/dim.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef enum { CSPH_KERNEL_CUBIC = 0, CSPH_KERNEL_WENDLAND2 = 1 } CsphKernelType;

typedef struct {
  const char    *name;
  CsphKernelType type;
  PetscReal      sigma;   /* normalisation in CSPH_DIM dimensions for h = 1 */
  PetscReal      support; /* in units of h */
} CsphKernel;

PETSC_EXTERN PetscFunctionList CsphKernelList;
PETSC_EXTERN PetscErrorCode    CsphKernelRegisterAll(void);
PETSC_EXTERN PetscErrorCode    CsphKernelFromName(MPI_Comm comm, const char *name, CsphKernel *k);

/* Cubic B-spline (Monaghan & Lattanzio 1985), sigma = 10/(7 pi) in 2-D, 1/pi in 3-D. */
static inline PetscReal CsphCubicW(PetscReal q)
{
  if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
  if (q < 2.0) {
    PetscReal t = 2.0 - q;
    return 0.25 * t * t * t;
  }
  return 0.0;
}
static inline PetscReal CsphCubicdW(PetscReal q)
{
  if (q < 1.0) return q * (-3.0 + 2.25 * q);
  if (q < 2.0) {
    PetscReal t = 2.0 - q;
    return -0.75 * t * t;
  }
  return 0.0;
}
/* Wendland C2 (Wendland 1995; Dehnen & Aly 2012) with support 2h, sigma = 7/(4 pi) in 2-D,
   21/(16 pi) in 3-D. */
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
static inline PetscReal CsphKernelQPeak(CsphKernelType kt)
{
  return kt == CSPH_KERNEL_WENDLAND2 ? 0.5 : 2.0 / 3.0;
}
/* W'_ab / h_ab of a pair at distance d with mean smoothing length hab */
static inline PetscReal CsphKernelGrad(CsphKernelType kt, PetscReal sigma, PetscReal d, PetscReal hab)
{
  const PetscReal q  = d / hab;
  const PetscReal dw = CsphKerneldWq(kt, q);
  return sigma * dw / CsphHPowGrad(hab);
}
/* W'/h for the pair of a particle with its own mirror image (axis or wall): below the q of the
   largest |W'| it grows as q_peak/q, the coupling of a finite-volume cell to its wall face
   (docs/method-notes.md 4); elsewhere the plain gradient. */
static inline PetscReal CsphKernelGradSelfImage(CsphKernelType kt, PetscReal sigma, PetscReal d, PetscReal hab)
{
  const PetscReal q = d / hab, qp = CsphKernelQPeak(kt);
  if (q < qp) return sigma * CsphKerneldWq(kt, qp) * (qp / q) / CsphHPowGrad(hab);
  return CsphKernelGrad(kt, sigma, d, hab);
}
/* h^DIM */
static inline PetscReal CsphHPow(PetscReal h)
{
#if CSPH_DIM == 2
  return h * h;
#else
  return h * h * h;
#endif
}
static inline PetscReal CsphKernelW(const CsphKernel *k, PetscReal q, PetscReal h)
{
  PetscReal w = k->type == CSPH_KERNEL_WENDLAND2 ? CsphWendland2W(q) : CsphCubicW(q);
  return k->sigma * w / CsphHPow(h);
}
static inline PetscReal CsphKerneldW(const CsphKernel *k, PetscReal q, PetscReal h)
{
  return k->sigma * CsphKerneldWq(k->type, q) / CsphHPow(h);
}

/* The elliptic kernel of -csph_h_aniso (docs/method-notes.md 7g): W_ab = sigma det(G) w(|G dx|) with the pair's
   G = (G_a + G_b)/2 of the two inverse smoothing tensors (symmetric in a, b, so grad_a W_ab = -grad_b W_ab).
   CsphAnisoPair sets q = |G dx|, det G and z = G G dx (grad_a W = sigma det G w'(q)/q z). */
static inline void CsphAnisoPair(const PetscReal Ga[CSPH_NSYM], const PetscReal Gb[CSPH_NSYM],
                                 const PetscReal dx[CSPH_DIM], PetscReal *q, PetscReal *det, PetscReal z[CSPH_DIM])
{
  PetscReal G[CSPH_NSYM], y[CSPH_DIM];
  for (int c = 0; c < CSPH_NSYM; c++) G[c] = 0.5 * (Ga[c] + Gb[c]);
  CsphSymMult(G, dx, y);
  CsphSymMult(G, y, z);
  *q   = PetscSqrtReal(CsphDot(y, y));
  *det = CsphSymDet(G);
}
/* ... its gradient's component along the pair line, e_ab . grad_a W = sigma det G w'(q) q/d (the isotropic pair's
   W'/h_ab): the pair keeps its contact problem on the line through the two particles (eqs. 12-17), and the
   correction's L, built from the same vectors, stays symmetric and makes the scheme consistent (without it the
   pair-line form of an elliptic kernel is not: its L is diag(2 g2, 2 g1)/(g1 + g2) for G = diag(g1, g2)) */
static inline PetscReal CsphAnisoGrad(CsphKernelType kt, PetscReal sigma, const PetscReal Ga[CSPH_NSYM],
                                      const PetscReal Gb[CSPH_NSYM], const PetscReal dx[CSPH_DIM], PetscReal d)
{
  PetscReal q, det, z[CSPH_DIM];
  CsphAnisoPair(Ga, Gb, dx, &q, &det, z);
  return sigma * det * CsphKerneldWq(kt, q) * q / d;
}
/* ... its true gradient grad_a W = gw e: the factor gw < 0 and the unit direction e of G G dx (-csph_h_aniso_form
   gradient) */
static inline PetscReal CsphAnisoGradTrue(CsphKernelType kt, PetscReal sigma, const PetscReal Ga[CSPH_NSYM],
                                          const PetscReal Gb[CSPH_NSYM], const PetscReal dx[CSPH_DIM],
                                          PetscReal e[CSPH_DIM])
{
  PetscReal q, det, z[CSPH_DIM];
  CsphAnisoPair(Ga, Gb, dx, &q, &det, z);
  const PetscReal nz = PetscSqrtReal(CsphDot(z, z));
  for (int k = 0; k < CSPH_DIM; k++) e[k] = z[k] / nz;
  return sigma * det * CsphKerneldWq(kt, q) * nz / q;
}
static inline PetscReal CsphAnisoW(const CsphKernel *k, const PetscReal Ga[CSPH_NSYM], const PetscReal Gb[CSPH_NSYM],
                                   const PetscReal dx[CSPH_DIM])
{
  PetscReal q, det, z[CSPH_DIM];
  CsphAnisoPair(Ga, Gb, dx, &q, &det, z);
  return k->sigma * det * (k->type == CSPH_KERNEL_WENDLAND2 ? CsphWendland2W(q) : CsphCubicW(q));
}

#ifdef __cplusplus
}
#endif
#endif
