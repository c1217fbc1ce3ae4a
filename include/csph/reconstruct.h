/* MUSCL reconstruction and kernel-gradient correction (docs/method.md sec. 4-5, eqs. 15-17).

   The correction matrix of particle a is L_a = sum_b S_b grad_a W_ab (x) (x_b - x_a) with the
   cross-sections S_b (the particle measure of the r-z half-plane, eq. 5; Cartesian S_b = m_b/rho_b),
   so the corrected gradient sum_b S_b (F_b - F_a) L_a^-1 grad_a W_ab is exact for linear F.
   L_a is symmetric positive semi-definite; near free surfaces and the axis its small eigenvalue
   drops, so eigenvalues below -csph_kgc_eig_min are raised to it before inverting (a
   continuous fallback that limits the correction to that factor). */
#ifndef CSPH_RECONSTRUCT_H
#define CSPH_RECONSTRUCT_H
#include <csph/dim.h>
#ifdef __cplusplus
extern "C" {
#endif

enum { CSPH_RECON_NONE = 0, CSPH_RECON_MUSCL = 1 };
enum { CSPH_CORR_NONE = 0, CSPH_CORR_KGC = 1 };
PETSC_EXTERN const char *CsphReconstructionNames[];
PETSC_EXTERN const char *CsphCorrectionNames[];

/* Reconstructed quantities: density, pressure, velocity components */
enum { CSPH_Q_RHO = 0, CSPH_Q_P, CSPH_Q_U };
#define CSPH_NQ (2 + CSPH_DIM)

/* Per-particle result of the gradient pass: L^-1 (symmetric storage of dim.h) and the corrected
   gradients of rho, P, U (g[CSPH_Q_U + i][j] = dU_i/dx_j). 96 bytes in 2-D, exchanged through
   the halo. */
#define CSPH_GRAD_PAD (CSPH_DIM == 2 ? 1 : 3)
typedef struct {
  PetscReal Li[CSPH_NSYM];
  PetscReal g[CSPH_NQ][CSPH_DIM];
  PetscReal pad[CSPH_GRAD_PAD];
} CsphGrad;

/* Solids: corrected gradients of the deviatoric stress, g[c][j] = dS_c/dx_j (dim.h storage of c) */
typedef struct {
  PetscReal g[CSPH_NSYM][CSPH_DIM];
} CsphStressGrad;

/* Slope limiter: from the particle's own estimate d = grad q . (x_b - x_a) and the pair
   difference D = q_b - q_a, the limited increment over the full pair distance. */
typedef PetscReal (*CsphLimiterFn)(PetscReal d, PetscReal D);
/* kind: one of the built-in limiters, which the pair loop calls inline (the call through f, 22
   times per 3-D solid pair, was a fifth of a 3-D run); CSPH_LIMITER_OTHER for any other */
typedef enum { CSPH_LIMITER_MINMOD, CSPH_LIMITER_VANLEER, CSPH_LIMITER_MC, CSPH_LIMITER_OTHER } CsphLimiterKind;
typedef struct {
  const char     *name;
  CsphLimiterFn   f;
  CsphLimiterKind kind;
} CsphLimiter;

static inline PetscReal CsphMinmod(PetscReal d, PetscReal D)
{
  return d * D <= 0 ? 0.0 : (PetscAbsReal(d) < PetscAbsReal(D) ? d : D);
}
static inline PetscReal CsphVanLeer(PetscReal d, PetscReal D)
{
  return d * D <= 0 ? 0.0 : 2.0 * d * D / (d + D);
}
static inline PetscReal CsphMC(PetscReal d, PetscReal D)
{
  if (d * D <= 0) return 0.0;
  PetscReal m = PetscMin(PetscMin(2.0 * PetscAbsReal(d), 2.0 * PetscAbsReal(D)), 0.5 * PetscAbsReal(d + D));
  return d > 0 ? m : -m;
}

PETSC_EXTERN PetscFunctionList CsphLimiterList;
PETSC_EXTERN PetscErrorCode    CsphLimiterRegisterAll(void);
PETSC_EXTERN PetscErrorCode    CsphLimiterFromName(MPI_Comm comm, const char *name, CsphLimiter *l);
/* Symmetric inverse (dim.h storage) with eigenvalues raised to at least emin. */
PETSC_EXTERN void CsphSymInverseClamped(const PetscReal L[CSPH_NSYM], PetscReal emin, PetscReal Li[CSPH_NSYM]);
/* Mirror image of a gradient record across coordinate k: L^-1 -> R L^-1 R, scalar gradients
   -> R g, velocity gradients -> R G R (R = diag with -1 at k). */
PETSC_EXTERN void CsphGradReflect(CsphGrad *g, PetscInt k, PetscBool noslip);
/* ... and of a stress gradient: component c of S flips with its parity, its derivative along k flips too.
   noslip: the ghost's velocity is -U(R x) and its stress S(R x) (no parity): G -> -G R, dS -> dS R */
PETSC_EXTERN void CsphStressGradReflect(CsphStressGrad *g, PetscInt k, PetscBool noslip);

#ifdef __cplusplus
}
#endif
#endif
