/* Elastic (Hooke's law for the deviator, shear modulus G) and elastic-perfectly plastic (von
   Mises yield stress Y, Wilkins 1964) solids. Both carry the deviatoric stress of
   include/csph/stress.h; the plastic one also the equivalent plastic strain of its returns. */
#include <csph/strength.h>
#include <csph/dim.h>
#include <csph/options.h>

typedef struct {
  PetscReal G, Y;
} Elastic;

static void Moduli(const CsphStrength *s, const CsphStrengthState *q, PetscReal *G, PetscReal *Y)
{
  const Elastic *d = (const Elastic *)s->data;
  (void)q;
  *G = d->G;
  *Y = d->Y;
}

static PetscErrorCode SetFromOptionsElastic(PetscOptionItems *PetscOptionsObject, CsphStrength *s, const char *material)
{
  Elastic *d = (Elastic *)s->data;

  PetscFunctionBegin;
  d->G = 1.0;
  d->Y = PETSC_MAX_REAL;
  PetscCall(CsphStrengthRequired(PetscOptionsObject, material, "shear_modulus", "shear modulus G", &d->G));
  PetscFunctionReturn(0);
}

static PetscErrorCode SetFromOptionsPlastic(PetscOptionItems *PetscOptionsObject, CsphStrength *s, const char *material)
{
  Elastic *d = (Elastic *)s->data;

  PetscFunctionBegin;
  PetscCall(SetFromOptionsElastic(PetscOptionsObject, s, material));
  d->Y = 1.0;
  PetscCall(CsphStrengthRequired(PetscOptionsObject, material, "yield", "yield stress Y (von Mises)", &d->Y));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphStrengthCreate_Elastic(CsphStrength *s)
{
  static const CsphStrengthOps ops = {SetFromOptionsElastic,  CSPH_NSYM, PETSC_FALSE, Moduli, NULL,
                                      CsphStrengthDestroyData};
  return CsphStrengthCreateWith(s, sizeof(Elastic), &ops);
}
PetscErrorCode CsphStrengthCreate_ElasticPlastic(CsphStrength *s)
{
  static const CsphStrengthOps ops = {SetFromOptionsPlastic,  CSPH_NSYM, PETSC_TRUE, Moduli, NULL,
                                      CsphStrengthDestroyData};
  return CsphStrengthCreateWith(s, sizeof(Elastic), &ops);
}
