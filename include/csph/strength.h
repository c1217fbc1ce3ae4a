/* Strength models: the deviatoric stress of a solid, per material (-csph_material_<name>_strength),
   registered by name like the equations of state. A model says how many stress components it
   needs in the state (CsphStateLayout's stress block is there only if some material asks for
   it: a gas run carries none) and, for the condensed-matter cases (docs/method.md sec. 6),
   gives the stress rates and the plastic correction. "none" (a fluid) is the only model so far;
   docs/howto.md shows how one is added. */
#ifndef CSPH_STRENGTH_H
#define CSPH_STRENGTH_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct CsphStrength CsphStrength;

typedef struct {
  /* reads -csph_material_<name>_* of this model */
  PetscErrorCode (*setfromoptions)(PetscOptionItems *PetscOptionsObject, CsphStrength *s, const char *material);
  /* components of deviatoric stress and whether an equivalent plastic strain is carried */
  PetscInt  nstress;
  PetscBool plastic;
  PetscErrorCode (*destroy)(CsphStrength *s);
} CsphStrengthOps;

struct CsphStrength {
  char            name[64]; /* registered name */
  CsphStrengthOps ops;
  void           *data;
};

PETSC_EXTERN PetscFunctionList CsphStrengthList;
PETSC_EXTERN PetscErrorCode    CsphStrengthRegisterAll(void);
/* The models (one file each in src/strength/): fill s->ops and allocate s->data */
PETSC_EXTERN PetscErrorCode CsphStrengthCreate_None(CsphStrength *s);

#ifdef __cplusplus
}
#endif
#endif
