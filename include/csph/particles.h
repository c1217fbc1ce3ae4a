/* Particle storage. The DMSwarm holds, per particle, the TS state block
   (x|r, y|z, U^x|U^r, U^y|U^z, eps, E) and the constants mass, rho0 (reference density,
   rho = rho0 exp(-eps)), material and a persistent id. Everything else is derived per RHS. */
#ifndef CSPH_PARTICLES_H
#define CSPH_PARTICLES_H
#include <petscdmswarm.h>
#ifdef __cplusplus
extern "C" {
#endif

enum { CSPH_X = 0, CSPH_Y, CSPH_UX, CSPH_UY, CSPH_EPS, CSPH_E, CSPH_NSTATE };

#define CSPH_FIELD_STATE "state"
#define CSPH_FIELD_MASS  "mass"
#define CSPH_FIELD_RHO0  "rho0"
#define CSPH_FIELD_MAT   "material"
#define CSPH_FIELD_ID    "id"

/* Per-particle data the pair loop reads, packed for the cache (one 96-byte record). */
typedef struct {
  PetscReal x[2], u[2];
  PetscReal rho, P, Z, h;
  PetscReal V;    /* m / (g rho): g = 2 pi (axisymmetric) or 1 (planar) */
  PetscReal r;    /* |radius| used by the pair factor (1 in planar) */
  PetscReal beta; /* weight of the near-axis scheme */
  PetscInt  src;  /* index in the unsorted particle arrays; < nown for owned particles */
  PetscInt  mat;  /* material (fills the padding: the record stays 96 bytes) */
} CsphPart;

/* Per-particle accumulators of the pair loop. */
typedef struct {
  PetscReal deps, du[2], dE;
} CsphAcc;

PETSC_EXTERN PetscErrorCode CsphParticlesCreate(MPI_Comm comm, DM *sw);

#ifdef __cplusplus
}
#endif
#endif
