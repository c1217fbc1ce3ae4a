/* Strength models: the deviatoric stress of a solid, per material (-csph_material_<name>_strength),
   registered by name like the equations of state. A model says how many stress components it
   needs in the state (CsphStateLayout's stress block is there only if some material asks for
   it: a gas run carries none), and gives the shear modulus G and the yield stress Y at a
   particle's state; the stress rate (include/csph/stress.h) and the radial return use them.
   Models: none (a fluid), elastic (G), elastic_plastic (G, Y: elastic-perfectly plastic, von
   Mises), johnson_cook (hardening, rate and thermal softening), drucker_prager (a granular
   material: yield growing with pressure, none in tension, G from a Poisson ratio); docs/howto.md shows how one is
   added. */
#ifndef CSPH_STRENGTH_H
#define CSPH_STRENGTH_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct CsphStrength CsphStrength;

/* What a model may read of a particle */
typedef struct {
  PetscReal rho, e; /* density, specific internal energy */
  PetscReal epsp;   /* equivalent plastic strain */
  PetscReal rate;   /* equivalent plastic strain rate of the last step */
  PetscReal P, K;   /* pressure and bulk modulus rho c^2 of the EOS (a pressure-dependent yield, a Poisson ratio) */
} CsphStrengthState;

typedef struct {
  /* reads -csph_material_<name>_* of this model */
  PetscErrorCode (*setfromoptions)(PetscOptionItems *PetscOptionsObject, CsphStrength *s, const char *material);
  /* components of deviatoric stress and whether an equivalent plastic strain is carried */
  PetscInt  nstress;
  PetscBool plastic;
  /* shear modulus and yield stress (PETSC_MAX_REAL: no yield); NULL for a fluid */
  void (*moduli)(const CsphStrength *s, const CsphStrengthState *q, PetscReal *G, PetscReal *Y);
  /* temperature (K) for the output, NULL if the model has none */
  PetscReal (*temperature)(const CsphStrength *s, const CsphStrengthState *q);
  PetscErrorCode (*destroy)(CsphStrength *s);
} CsphStrengthOps;

struct CsphStrength {
  char            name[64]; /* registered name */
  CsphStrengthOps ops;
  void           *data;
};

PETSC_EXTERN PetscFunctionList CsphStrengthList;
PETSC_EXTERN PetscErrorCode    CsphStrengthRegisterAll(void);
/* Allocates zeroed data of the given size for s and installs the ops table (the model create
   functions); CsphStrengthDestroyData frees data of one PetscMalloc'ed block */
PETSC_EXTERN PetscErrorCode CsphStrengthCreateWith(CsphStrength *s, size_t datasize, const CsphStrengthOps *ops);
PETSC_EXTERN PetscErrorCode CsphStrengthDestroyData(CsphStrength *s);
/* A required positive parameter -csph_material_<material>_<key> (inside SetFromOptions): a steel and a
   beryllium differ by a factor of two, so there is no default; the case says which. *v: the -help default */
PETSC_EXTERN PetscErrorCode CsphStrengthRequired(PetscOptionItems *, const char *material, const char *key,
                                                 const char *help, PetscReal *v);
/* The models (one file each in src/strength/): fill s->ops and allocate s->data */
PETSC_EXTERN PetscErrorCode CsphStrengthCreate_None(CsphStrength *s);
PETSC_EXTERN PetscErrorCode CsphStrengthCreate_Elastic(CsphStrength *s);
PETSC_EXTERN PetscErrorCode CsphStrengthCreate_ElasticPlastic(CsphStrength *s);
PETSC_EXTERN PetscErrorCode CsphStrengthCreate_JohnsonCook(CsphStrength *s);
PETSC_EXTERN PetscErrorCode CsphStrengthCreate_DruckerPrager(CsphStrength *s);

#ifdef __cplusplus
}
#endif
#endif
