/* Derived quantities of particles from their state rows, in separate steps (each a loop over
   the particles): density and internal energy, EOS (per material over index lists), pair
   records (kinematics), geometric measures (volume, radius), smoothing length, near-axis weight,
   and the admissibility check. The RHS, the time-step estimate and the output each run them on
   their own CsphView, so none borrows another's buffers. */
#ifndef CSPH_DERIVE_H
#define CSPH_DERIVE_H
#include <csph/geometry.h>
#include <csph/material.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  PetscInt   cap;
  PetscReal *rho, *e, *P, *c;
  PetscReal *rhomax; /* the largest density reached (compaction EOS; rho where the run carries no history) */
  PetscReal *derr;   /* rho / rho_own - 1 (snapshots: CsphRHSOwnDensity) */
  PetscReal *G;      /* shear modulus (0 for a fluid), set only if the state carries stress */
  PetscReal *vm;     /* von Mises stress (snapshots of solids) */
  PetscReal *T;      /* temperature of the strength model (snapshots of solids; 0 without one) */
  PetscReal *burn;   /* burn fraction of explosives (0 for inert materials) */
  CsphPart  *rec;    /* pair records (allocated with CsphViewReserve(..., PETSC_TRUE)) */
  PetscInt  *matidx; /* particles grouped by material */
  PetscInt   matstart[CSPH_MAX_MATERIALS + 1];
} CsphView;

/* Everything the derivation reads besides the particles */
typedef struct {
  const CsphGeometry    *geom;
  const CsphScheme      *scheme; /* as configured: its near-axis switch */
  const CsphMaterials   *mats;
  const CsphStateLayout *layout;
  PetscReal              eta, h_max, axis_zone, axis_blend;
  PetscBool              cap_held;  /* -csph_h_max_weight held */
  PetscReal              h_stretch; /* -csph_h_stretch */
  PetscReal              h_aniso;   /* -csph_h_aniso */
  PetscReal              t;         /* time of the state (a programmed burn's fraction depends on it) */
} CsphDeriveCtx;

PETSC_EXTERN PetscErrorCode CsphViewReserve(CsphView *v, PetscInt n, PetscBool records);
PETSC_EXTERN PetscErrorCode CsphViewDestroy(CsphView *v);

/* The steps */
PETSC_EXTERN void CsphDeriveDensityEnergy(const CsphStateLayout *L, PetscInt n, const PetscReal *st,
                                          const PetscReal *rho0, PetscReal *rho, PetscReal *e, PetscReal *rhomax);
PETSC_EXTERN void CsphDeriveEOS(const CsphMaterials *mats, PetscInt n, const PetscInt *mat, CsphView *v);
/* Solids: shear modulus G of each particle, and c raised to the longitudinal sound speed
   c_l^2 = c^2 + 4G/(3 rho) (the impedance of the normal contact problem and the CFL speed) */
PETSC_EXTERN void CsphDeriveStrength(const CsphMaterials *mats, const CsphStateLayout *L, const PetscReal *st,
                                     CsphView *v);
/* Explosives: the burn fraction F at time t, and P = F P_eos in the view and records of a programmed burn
   (after the smoothing lengths: the front is some h wide); c is left unscaled (the unreacted charge is
   as stiff to the contact solver as its products) */
PETSC_EXTERN void CsphDeriveBurn(const CsphMaterials *mats, PetscReal t, const PetscReal *tl, const PetscReal *rho0,
                                 CsphView *v, CsphPart *rec);
PETSC_EXTERN void CsphDeriveRecords(const CsphStateLayout *L, PetscInt n, const PetscReal *st, const CsphView *v,
                                    const PetscInt *mat, CsphPart *rec);
PETSC_EXTERN void CsphDeriveMeasures(const CsphGeometry *geom, PetscInt n, const PetscReal *mass, CsphPart *rec);
/* -csph_h_stretch (docs/method-notes.md 7f): the factor sigma_max / det(F)^(1/dim) of the deformation gradient
   F = I + D (D row major, the state's stretch block), the lattice's largest spacing over its mean (>= 1) */
PETSC_EXTERN PetscReal CsphStretchFactor(const PetscReal *D);
/* The factor on eta sqrt(S) of -csph_h_stretch: the kernel must reach the long spacing sqrt(S) f within 2h/kappa, so
   h = max(eta sqrt(S), kappa sqrt(S) f / 2), at most fmax eta sqrt(S). kappa = 1.76: at eta = 1.35 the square
   lattice's kernel sum stays within 0.1 % of its own up to a strain of 2.35 (docs/method-notes.md 7e, the table),
   f = 1.53 = 2 eta / kappa, where the isotropic h still suffices (Sod's lattices are left alone) */
#define CSPH_STRETCH_KAPPA 1.76
PETSC_EXTERN PetscReal CsphStretchH(const PetscReal *D, PetscReal eta, PetscReal fmax);
/* -csph_h_aniso (docs/method-notes.md 7g, 2-D): the axis ratio a1/a2 = min(s1/s2, rmax) of the elliptic kernel of a
   fluid whose deformation gradient is F = I + D (s1 >= s2 its singular values), and the unit long axis v1 (the
   eigenvector of F F^T for s1^2); the inverse smoothing tensor G = v1 v1^T/a1 + v2 v2^T/a2 of semi-axes a1, a1/ratio
   (dim.h storage) */
PETSC_EXTERN PetscReal CsphAnisoRatio(const PetscReal *D, PetscReal rmax, PetscReal v1[CSPH_DIM]);
PETSC_EXTERN void      CsphAnisoG(const PetscReal *D, PetscReal rmax, PetscReal a1, PetscReal G[CSPH_NSYM]);
/* h of every record (the stretch factor of fluids from the state rows st when the layout has the block) */
PETSC_EXTERN PetscReal CsphDeriveSmoothing(const CsphDeriveCtx *ctx, const PetscReal *st, PetscInt n, CsphPart *rec);
/* Local index of the lowest-id inadmissible particle among the first n (-1: none): rho > 0,
   c^2 >= 0 (the EOS flags c = -1), inside the geometry (r > 0), a finite state */
PETSC_EXTERN PetscInt CsphDeriveFirstInadmissible(const CsphStateLayout *L, PetscInt n, const PetscReal *st,
                                                  const CsphView *v, const CsphPart *rec, const PetscInt *id);

/* What a strength model reads of particle i of view v (row: its state row), rate 0; K the EOS's bulk
   modulus rho c^2 (the caller's: the view's c is raised to c_l by CsphDeriveStrength) */
static inline CsphStrengthState CsphViewStrengthState(const CsphView *v, const CsphStateLayout *L, const PetscReal *row,
                                                      PetscInt i, PetscReal K)
{
  const CsphStrengthState q = {v->rho[i], v->e[i], L->plastic >= 0 ? row[L->plastic] : 0.0, 0.0, v->P[i], K};
  return q;
}

/* After each accepted step, the history of each particle from the step check's view v: the
   compaction block takes the largest compaction reached (max(crush, -eps)); the deviatoric stress of
   every plastic particle is returned to its yield surface (radial return, include/csph/stress.h) and
   the equivalent plastic strain incremented. The work is already in e (the stress power went there),
   so nothing else changes. */
PETSC_EXTERN PetscErrorCode CsphMaterialsAfterStep(const CsphMaterials *m, const CsphStateLayout *L, PetscInt n,
                                                   PetscReal *st, const PetscInt *mat, const CsphView *v, PetscReal dt);

/* All steps for n particles, of which the first nown are checked; returns the largest h and
   the first inadmissible owned particle (-1: none). rec: v->rec or the caller's records. */
PETSC_EXTERN void CsphDerive(const CsphDeriveCtx *ctx, PetscInt n, PetscInt nown, const PetscReal *st,
                             const CsphConstants *k, CsphView *v, CsphPart *rec, PetscReal *hmax, PetscInt *bad);

#ifdef __cplusplus
}
#endif
#endif
