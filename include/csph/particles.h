/* Particle storage and the records the pair passes read.

   The DMSwarm holds the fields of the table in include/csph/fields.h: the TS state block
   (include/csph/state.h) and the constants mass, rho0 (reference density, rho = rho0 exp(-eps)),
   material and a persistent id. Everything else is derived per RHS (include/csph/derive.h). */
#ifndef CSPH_PARTICLES_H
#define CSPH_PARTICLES_H
#include <petscdmswarm.h>
#include <csph/state.h>
#ifdef __cplusplus
extern "C" {
#endif

/* Per-particle data the pair loop reads, packed for the cache (one 96-byte record in 2-D). */
typedef struct {
  PetscReal x[CSPH_DIM], u[CSPH_DIM];
  PetscReal rho, P, Z, h;
  PetscReal V;    /* m / (g rho): g = 2 pi (axisymmetric) or 1 (Cartesian) */
  PetscReal r;    /* radius used by the pair factor (1 in Cartesian geometry) */
  PetscReal beta; /* weight of the near-axis scheme */
  PetscInt  src;  /* index in the unsorted particle arrays; < nown for owned particles */
  PetscInt  mat;  /* material (fills the padding: the record stays 96 bytes in 2-D) */
} CsphPart;

/* -csph_h_aniso: the inverse smoothing tensor of each record (a parallel array, there only with the option) */
typedef struct {
  PetscReal G[CSPH_NSYM];
} CsphAnisoPart;
/* ... and with its true gradient, the full correction matrix (row major): its raw sum, then its inverse */
typedef struct {
  PetscReal L[CSPH_DIM * CSPH_DIM];
} CsphFullL;

/* Per-particle accumulators of the pair loop. */
typedef struct {
  PetscReal deps, du[CSPH_DIM], dE;
} CsphAcc;

/* Solids: the stress a pair sees and the shear impedance (a parallel array to the records, there
   only if the state carries stress, so a gas run's records and loop stay as they are) */
typedef struct {
  PetscReal S[CSPH_NSYM]; /* deviatoric stress (dim.h storage) */
  PetscReal Zs;           /* shear impedance rho c_s = sqrt(rho G), 0 for a fluid */
} CsphSolidPart;
/* ... and its accumulator: the velocity gradient G_ij = dU_i/dx_j (row major) from the contact velocities */
typedef struct {
  PetscReal gu[CSPH_DIM * CSPH_DIM];
} CsphSolidAcc;
/* Constant per-particle fields (the CSPH_FIELD_F_HALO fields of the table), owned then halo */
typedef struct {
  PetscInt   cap;
  PetscReal *mass, *rho0;
  PetscInt  *mat, *id;
  PetscReal *tl; /* light time of a programmed burn (include/csph/eos.h CsphBurn) */
} CsphConstants;
/* Where the array of swarm field f sits in CsphConstants (0: not a constant) */
PETSC_EXTERN const size_t CsphConstantsOffset[CSPH_NSWARMFIELDS];
static inline void      **CsphConstantsArray(CsphConstants *k, PetscInt f)
{
  return (void **)((char *)k + CsphConstantsOffset[f]);
}
PETSC_EXTERN PetscErrorCode CsphConstantsReserve(CsphConstants *k, PetscInt n);
PETSC_EXTERN PetscErrorCode CsphConstantsDestroy(CsphConstants *k);

/* The particles of a run: the swarm, its state layout and the global count. */
typedef struct {
  DM              sw;
  CsphStateLayout layout;
  PetscInt        nglobal;
} CsphParticles;

/* A swarm with every stored field of the table (state of block size L->bs). */
PETSC_EXTERN PetscErrorCode CsphParticlesCreate(MPI_Comm comm, const CsphStateLayout *L, CsphParticles *p);
PETSC_EXTERN PetscErrorCode CsphParticlesDestroy(CsphParticles *p);
/* Moves particles to the ranks in their DMSwarm rank field, then CsphParticlesSortById. */
PETSC_EXTERN PetscErrorCode CsphParticlesMigrate(CsphParticles *p);
/* Local particles in id order, every stored field permuted alike. */
PETSC_EXTERN PetscErrorCode CsphParticlesSortById(CsphParticles *p);
/* Checks out / restores every stored field (f[CSPH_FLD_*]) */
PETSC_EXTERN PetscErrorCode CsphParticlesGetFields(CsphParticles *p, void *f[CSPH_NSWARMFIELDS]);
PETSC_EXTERN PetscErrorCode CsphParticlesRestoreFields(CsphParticles *p, void *f[CSPH_NSWARMFIELDS]);
/* The constant fields of the local particles, in the swarm's own arrays (the state field may be
   checked out as the TS vector meanwhile) */
PETSC_EXTERN PetscErrorCode CsphParticlesGetConstants(CsphParticles *p, CsphConstants *k);
PETSC_EXTERN PetscErrorCode CsphParticlesRestoreConstants(CsphParticles *p, CsphConstants *k);
/* Bytes of one component of a field in memory */
PETSC_EXTERN size_t CsphFieldBytes(const CsphField *f);

#ifdef __cplusplus
}
#endif
#endif
