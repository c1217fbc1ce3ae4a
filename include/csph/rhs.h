/* The right-hand side of the particle ODE system, in the order the data flows:
   halo (stage state of neighbours) -> derive (include/csph/derive.h) -> mirror ghosts ->
   neighbours (cell lists, sorted records) -> gradients (MUSCL / correction) -> pair fluxes
   (src/scheme/interact.c, docs/method.md eqs. 12-17) -> geometric sources (include/csph/geometry.h). */
#ifndef CSPH_RHS_H
#define CSPH_RHS_H
#include <csph/physics.h>
#include <csph/halo.h>
#include <csph/neighbours.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_SL_N 33

typedef struct {
  PetscLogEvent rhs, halo, derive, neigh, grad, pairs;
} CsphRHSEvents;

/* The first (lowest-id) inadmissible particle of an evaluation, agreed by every rank. */
typedef struct {
  PetscBool set;
  PetscInt  id, step;
  PetscReal t, x[CSPH_DIM], u[CSPH_DIM], rho, e, P;
  char      what[128];
} CsphFailure;

typedef struct {
  MPI_Comm               comm;
  const CsphPhysics     *ph;
  const CsphDomain      *dom;
  const CsphStateLayout *L;
  CsphHalo              *halo;
  CsphRHSEvents          ev;
  /* arrays of one evaluation: owned [0, nown), halo, then mirror ghosts (records only) */
  PetscInt        cap;
  PetscReal      *st;        /* (nown + nhalo) x bs state rows */
  CsphConstants   k;         /* constants of owned + halo, set by CsphHaloBuild */
  CsphView        view;      /* derived quantities of owned + halo */
  CsphRecords     rec;       /* pair records in creation order */
  CsphPart       *ps;        /* ... cell-sorted */
  CsphAcc        *acc;       /* accumulators in sorted order */
  CsphGrad       *gu, *gs;   /* gradient-pass results, unsorted and cell-sorted */
  CsphSolidPart  *su, *ss;   /* solids only: per record (creation order, then cell-sorted) */
  CsphSolidAcc   *sacc;      /* ... accumulators in sorted order */
  CsphStressGrad *sgu, *sgs; /* ... stress gradients (MUSCL), unsorted and cell-sorted */
  CsphAnisoPart  *au, *as;   /* -csph_h_aniso only: per record (creation order, then cell-sorted) */
  CsphFullL      *lu, *ls; /* ... -csph_h_aniso_form gradient only: L^-1 unsorted and cell-sorted (NULL: L symmetric) */
  CsphCellList    cl;
  PetscReal       hmax;           /* largest h of the evaluation, over all ranks */
  PetscReal       pbg;            /* background pressure of the near-axis zone's axial force (-csph_axis_background) */
  PetscReal       sl;             /* the square (cubic) lattice's own kernel sum at h = eta (-csph_volume_relax) */
  PetscReal       slt[CSPH_SL_N]; /* -csph_h_stretch: that sum at h = eta f, f from 1 to the largest factor */
  /* step context set by the time loop: the state at the start of the step (for the halo-reach
     check) and the time of the stage */
  const PetscReal *x0;
  PetscReal        t;
  /* result: a stage state was inadmissible (or the halo too short); the TS step is rejected */
  CsphFailure fail;
} CsphRHS;

PETSC_EXTERN PetscErrorCode CsphRHSCreate(MPI_Comm comm, const CsphPhysics *ph, const CsphDomain *dom,
                                          const CsphStateLayout *L, CsphHalo *halo, CsphRHS *r);
PETSC_EXTERN PetscErrorCode CsphRHSDestroy(CsphRHS *r);
/* F(X) for the nown owned rows of X. On an inadmissible stage state F = 0 and r->fail is set
   on every rank (collective); the caller rejects the stage. */
PETSC_EXTERN PetscErrorCode CsphRHSEvaluate(CsphRHS *r, const PetscReal *X, PetscReal *F);
/* The density of each owned particle's own volume (rho s, s the kernel sum of the neighbours'
   volumes, 1 where they tile the space) and whether its neighbourhood is complete (not a free
   surface): an independent check of the density the scheme evolves (snapshot field
   density_error = rho/rho_own - 1 = 1/s - 1). */
PETSC_EXTERN PetscErrorCode CsphRHSOwnDensity(CsphRHS *r, const PetscReal *X, PetscReal *rho_own, PetscBool *interior);
/* The passes, for tests */
PETSC_EXTERN PetscErrorCode CsphRHSNeighbours(CsphRHS *r);
PETSC_EXTERN PetscErrorCode CsphRHSGradients(CsphRHS *r);
PETSC_EXTERN PetscErrorCode CsphRHSPairs(CsphRHS *r);
/* Visits every pair the force pass visits (sorted indices, dx = x_i - x_j), for tests */
typedef void (*CsphPairVisitor)(const CsphPart *a, const CsphPart *b, void *ctx);
PETSC_EXTERN PetscErrorCode CsphRHSVisitPairs(CsphRHS *r, CsphPairVisitor fn, void *ctx);

/* Fills f with the lowest-id flagged particle (local index bad, -1: none here), collective;
   returns whether any rank flagged one. */
PETSC_EXTERN PetscErrorCode CsphFailureAgree(MPI_Comm comm, const CsphStateLayout *L, PetscInt bad, const PetscReal *st,
                                             const CsphView *v, const PetscInt *id, PetscReal t, const char *what,
                                             CsphFailure *f, PetscBool *any);

#ifdef __cplusplus
}
#endif
#endif
