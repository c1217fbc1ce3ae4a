/* No strength: a fluid. No stress in the state. */
#include <csph/strength.h>

static PetscErrorCode SetFromOptions(PetscOptionItems *PetscOptionsObject, CsphStrength *s, const char *material)
{
  (void)PetscOptionsObject;
  (void)s;
  (void)material;
  return 0;
}

PetscErrorCode CsphStrengthCreate_None(CsphStrength *s)
{
  s->ops.setfromoptions = SetFromOptions;
  s->ops.nstress        = 0;
  s->ops.plastic        = PETSC_FALSE;
  s->ops.moduli         = NULL;
  s->ops.temperature    = NULL;
  s->ops.destroy        = NULL;
  s->data               = NULL;
  return 0;
}
