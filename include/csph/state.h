/* The ODE state of a particle, described at run time (built at set-up from what the scene
   needs). Every reader and writer of the TS state uses these offsets; a gas run carries no
   stress slots. Block order: position, velocity, eps, energy, then the optional blocks. */
#ifndef CSPH_STATE_H
#define CSPH_STATE_H
#include <csph/dim.h>
#include <petscvec.h>
#include <csph/fields.h>
#ifdef __cplusplus
extern "C" {
#endif

/* What the energy slot holds: E = e + |U|^2/2 (the talk's eqs. 14, 17; total energy conserved
   to round-off by every RK step), or e (same semi-discrete exchange, de = dE - U.dU; e cannot go
   negative through the O(dt^2) kinetic-energy error of E - |U|^2/2), or both (dual: E in the
   energy slot, conserved exactly, and e tracked beside it; the pressure takes e = E - |U|^2/2
   where that is at least -csph_dual_eta of E, the tracked e where the flow is so cold or so fast
   that E - |U|^2/2 is mostly the error of two large numbers; docs/method-notes.md 9). */
typedef enum { CSPH_ENERGY_TOTAL = 0, CSPH_ENERGY_INTERNAL = 1, CSPH_ENERGY_DUAL = 2 } CsphEnergyForm;
PETSC_EXTERN const char *CsphEnergyNames[];

/* Physical unit of a block, for the error norm of adaptive time steps (CsphStateTolerances). */
typedef enum {
  CSPH_UNIT_LENGTH,
  CSPH_UNIT_VELOCITY,
  CSPH_UNIT_STRAIN,
  CSPH_UNIT_SPECIFIC_ENERGY,
  CSPH_UNIT_STRESS,
  CSPH_UNIT_NONE
} CsphUnit;

#define CSPH_MAX_BLOCKS 10

typedef struct {
  const char *name;
  PetscInt    offset, n;
  CsphUnit    unit;
  CsphParity  parity; /* under a mirror: position and velocity are vectors, the rest as declared */
} CsphStateBlock;

typedef struct {
  PetscInt       dim;             /* = CSPH_DIM */
  PetscInt       bs;              /* state entries per particle */
  PetscInt       x, u, eps, E;    /* offsets: position (dim), velocity (dim), log volumetric strain, energy */
  PetscInt       stress, nstress; /* deviatoric stress (symmetric, CSPH_NSYM or more): -1, 0 if absent */
  PetscInt       plastic;         /* equivalent plastic strain: -1 if absent */
  PetscInt       eint;            /* tracked internal energy of the dual form: -1 if absent */
  PetscInt       crush;           /* compaction history log(rho_max/rho0) = max over time of -eps: -1 if absent */
  PetscInt       stretch; /* -csph_h_stretch: the fluid's deformation gradient less I (dim x dim): -1 if absent */
  CsphEnergyForm energy;
  PetscReal      dual_eta; /* dual form: E - |U|^2/2 is used where it is >= dual_eta E */
  PetscInt       nblock;
  CsphStateBlock block[CSPH_MAX_BLOCKS];
} CsphStateLayout;

/* What a scene asks of the state, beyond the gas block. */
typedef struct {
  PetscInt  stress; /* components of deviatoric stress (0: no strength anywhere) */
  PetscBool plastic;
  PetscBool compaction; /* some material's EOS remembers the largest density reached */
  PetscBool stretch;    /* h follows the lattice's largest stretch (-csph_h_stretch) */
} CsphStateNeeds;

PETSC_EXTERN PetscErrorCode CsphStateLayoutSetUp(CsphStateLayout *L, CsphEnergyForm energy,
                                                 const CsphStateNeeds *needs);
/* Specific internal energy of a state row with kinetic energy k (the energy form decides) */
static inline PetscReal CsphStateInternal(const CsphStateLayout *L, const PetscReal *s, PetscReal k)
{
  if (L->energy == CSPH_ENERGY_INTERNAL) return s[L->E];
  if (L->energy == CSPH_ENERGY_DUAL) {
    const PetscReal eE = s[L->E] - k;
    return eE >= L->dual_eta * s[L->E] ? eE : s[L->eint];
  }
  return s[L->E] - k;
}
/* Dual form, after a step: the tracked e takes E - |U|^2/2 wherever the pressure uses that */
PETSC_EXTERN void CsphStateDualSync(const CsphStateLayout *L, PetscInt n, PetscReal *st);

/* Reference scales of each unit (a length, a velocity, a stress): the absolute tolerance of a
   block is atol times its scale, so an adaptive error norm never mixes metres and pascals. */
typedef struct {
  PetscReal length, velocity, stress;
} CsphScales;
/* Fills vatol, vrtol (vectors of the state's size and block size) from the layout. */
PETSC_EXTERN PetscErrorCode CsphStateTolerances(const CsphStateLayout *L, const CsphScales *s, PetscReal atol,
                                                PetscReal rtol, Vec vatol, Vec vrtol);

/* The block of a CSPH_AT_STATE field (the block of its name), -1 if this run has none */
static inline PetscInt CsphStateBlockOf(const CsphStateLayout *L, const CsphField *f)
{
  for (PetscInt b = 0; b < L->nblock; b++) {
    const char *p = L->block[b].name, *q = f->name;
    while (*p && *p == *q) p++, q++;
    if (*p == *q) return b;
  }
  return -1;
}
/* Whether a field is written in a run with this layout */
static inline PetscBool CsphFieldPresent(const CsphStateLayout *L, const CsphField *f)
{
  if ((f->flags & CSPH_FIELD_F_SOLID) && L->nstress <= 0) return PETSC_FALSE;
  return (PetscBool)(f->source != CSPH_AT_STATE || CsphStateBlockOf(L, f) >= 0);
}

/* Kinetic energy |U|^2/2 of a state row (coordinate order, as the pair loop sums) */
static inline PetscReal CsphStateKinetic(const CsphStateLayout *L, const PetscReal *s)
{
  PetscReal k = s[L->u] * s[L->u];
  for (int d = 1; d < CSPH_DIM; d++) k += s[L->u + d] * s[L->u + d];
  return 0.5 * k;
}

#ifdef __cplusplus
}
#endif
#endif
