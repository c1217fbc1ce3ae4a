/* Domain decomposition and halo.

   Particles are binned into coarse cells of side >= `reach`, the largest distance two particles
   can have at the start of a step and still interact at any stage of it (kernel support with a
   margin for growth of h, plus the relative motion allowed by the CFL limit). Each coarse cell
   has an owner rank; a particle lives on the owner of its cell and is sent as a halo ghost to
   the owners of the 3^DIM - 1 surrounding cells (wrapping periodic sides, with the shift the
   receiver adds) whose particles it can reach: a particle b goes to cell c only if it lies within
   CsphHaloAllow(h_b) + CsphHaloAllow(H_c) of c's box, H_c the largest h in c, so that a few large
   h do not make every cell send its whole width (docs/method-notes.md 8). The halo is a PetscSF
   from owned particles (roots) to ghost slots (leaves), broadcast at every RHS evaluation so each
   RK stage sees current neighbour states. */
#ifndef CSPH_HALO_H
#define CSPH_HALO_H
#include <petscsf.h>
#include <csph/boundary.h>
#include <csph/derive.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef enum { CSPH_BALANCE_NONE = 0, CSPH_BALANCE_SLAB = 1, CSPH_BALANCE_METIS = 2 } CsphBalanceType;
PETSC_EXTERN const char *CsphBalanceNames[];

/* Coarse cells and their owners */
typedef struct {
  MPI_Comm    comm;
  PetscMPIInt rank, nranks;
  PetscReal   lo[CSPH_DIM], csize[CSPH_DIM];
  PetscInt    nc[CSPH_DIM];
  PetscInt   *owner; /* coarse cell -> rank */
  PetscInt    ncap;
  PetscReal   support, cfl; /* kernel support (units of h) and CFL number: the reach policy */
  PetscReal   reach;        /* coarse cell side lower bound */
  PetscBool   grid_valid;
  /* load balancing */
  CsphBalanceType balance;
  PetscReal       balance_threshold; /* repartition when max/mean load exceeds this */
  PetscReal       imbalance;         /* max/mean particles per rank after the last decomposition */
  PetscReal       imbalance_max;     /* largest seen over the run, after balancing */
  PetscReal       imbalance0;        /* after the first decomposition */
  PetscReal       achieved;          /* imbalance right after the last (re)partitioning */
  PetscInt        repartitions;
  PetscInt        step; /* for the "repartitioned" message */
} CsphPartition;

/* The distance a particle of smoothing length h may need, counted from its own side, to every
   particle it can interact with until the next halo build: half the kernel support with 25 % growth
   of h, plus its own motion, at most CFL h per step. A pair (a, b) is covered while
   support (h_a + h_b)/2 + |dx_a| + |dx_b| <= allow(h_a0) + allow(h_b0) (0 at the build). */
static inline PetscReal CsphHaloAllow(const CsphPartition *p, PetscReal h)
{
  return h * (0.625 * p->support + PetscMin(p->cfl, 1.0));
}

/* Ghost copies of other ranks' (and periodic images of own) particles within reach. */
typedef struct {
  PetscSF      sf; /* roots: owned particles; leaves: halo slots */
  PetscInt     nown, nleaf;
  PetscReal   *shift; /* nleaf x DIM periodic shift added on arrival */
  PetscInt    *scode; /* per leaf: CsphImageCode of the shift */
  PetscReal   *allow; /* per owned particle: CsphHaloAllow of its h at the build */
  PetscInt     cap_allow;
  MPI_Datatype state_type, grad_type[2]; /* the gradient records: of the gas quantities, of the stress */
  size_t       grad_bytes[2];
} CsphHalo;

/* Which periodic image (shift counts in -3..3 per coordinate) a copy is: part of the sort key
   that orders cells the same way on every rank. */
static inline PetscInt CsphImageCode(const PetscInt s[CSPH_DIM])
{
  PetscInt c = 0;
  for (int d = 0; d < CSPH_DIM; d++) c = c * 7 + (s[d] + 3);
  return c;
}

PETSC_EXTERN PetscErrorCode CsphPartitionSetFromOptions(MPI_Comm comm, CsphPartition *p);
PETSC_EXTERN PetscErrorCode CsphPartitionDestroy(CsphPartition *p);
/* Periodic wrap, coarse grid (reach from hmax, the largest smoothing length), owners, and each
   particle's destination in the swarm's rank field (CsphParticlesMigrate moves them). */
PETSC_EXTERN PetscErrorCode CsphDecompose(CsphPartition *part, const CsphDomain *dom, PetscReal hmax, CsphParticles *P);

PETSC_EXTERN PetscErrorCode CsphHaloCreate(CsphHalo *h);
/* The halo SF after a migration, and the constants of owned + halo particles into k; hs[i * stride]
   is the smoothing length of owned particle i. */
PETSC_EXTERN PetscErrorCode CsphHaloBuild(const CsphPartition *part, const CsphDomain *dom, CsphParticles *P,
                                          const PetscReal *hs, PetscInt stride, CsphHalo *h, CsphConstants *k);
/* Stage state rows of the halo: X (owned rows) broadcast into g, then the periodic shifts. */
PETSC_EXTERN PetscErrorCode CsphHaloState(CsphHalo *h, const CsphStateLayout *L, const PetscReal *X, PetscReal *g);
/* Gradient records of owned particles into the halo slots after them. */
PETSC_EXTERN PetscErrorCode CsphHaloGrad(CsphHalo *h, void *grad, size_t bytes);
PETSC_EXTERN PetscErrorCode CsphHaloDestroy(CsphHalo *h);

#ifdef __cplusplus
}
#endif
#endif
