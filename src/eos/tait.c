/* Tait (Murnaghan) liquid: P = B [(rho/rho0)^n - 1], barotropic (P does not depend on e),
   c^2 = dP/drho = n B / rho0 (rho/rho0)^(n - 1). Tension is carried down to the cut-off
   -csph_material_<name>_pcut (a negative pressure, default -B/10); below it the pressure is
   held at the cut-off (a cap, not a failure: the liquid cavitates and carries no more tension;
   the sound speed follows the formula above). The shock slope of the two-shock impedance is
   (1 + K')/4 with K' = n (docs/method.md; docs/materials.md: liquid tin, n = 7,
   B = rho0 c0^2 / n). */
#include <csph/eos.h>
#include <csph/options.h>

typedef struct {
  PetscReal rho0, B, n, pcut;
} Tait;

static void Eval(const CsphMaterial *m, PetscInt n, const PetscInt *idx, const PetscReal *rho, const PetscReal *e,
                 const PetscReal *rhomax, PetscReal *P, PetscReal *c)
{
  (void)rhomax;
  const Tait *d = (const Tait *)m->data;
  (void)e;
  for (PetscInt k = 0; k < n; k++) {
    const PetscInt  i = idx[k];
    const PetscReal x = rho[i] / d->rho0, xn1 = PetscPowReal(x, d->n - 1.0);
    P[i] = PetscMax(d->B * (xn1 * x - 1.0), d->pcut);
    c[i] = PetscSqrtReal(d->n * d->B / d->rho0 * xn1);
  }
}

static PetscReal Pmin(const CsphMaterial *m)
{
  return ((const Tait *)m->data)->pcut;
}
static PetscReal ShockSlope(const CsphMaterial *m)
{
  return 0.25 * (1.0 + ((const Tait *)m->data)->n);
}

static PetscErrorCode SetFromOptions(PetscOptionItems *PetscOptionsObject, CsphMaterial *m)
{
  Tait *d = (Tait *)m->data;

  PetscFunctionBegin;
  PetscCall(CsphMaterialReal(m, "rho0", "Tait: reference density", 1000.0, &d->rho0, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "B", "Tait: pressure constant B = rho0 c0^2 / n", 3.07e8, &d->B, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "n", "Tait: exponent n", 7.0, &d->n,
                             CSPH_RANGE(1.0, PETSC_MAX_REAL, PETSC_FALSE, PETSC_FALSE)));
  PetscCall(CsphMaterialReal(m, "pcut", "Tait: lowest (cut-off, tension) pressure, <= 0 (default -B/10)", -0.1 * d->B,
                             &d->pcut, CSPH_RANGE(-PETSC_MAX_REAL, 0.0, PETSC_FALSE, PETSC_FALSE)));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphEOSCreate_Tait(CsphMaterial *m)
{
  static const CsphEOSOps ops = {SetFromOptions,     Eval,       CsphEOSEnergyBarotropic, Pmin, ShockSlope,
                                 CsphEOSDestroyData, PETSC_FALSE};
  return CsphEOSCreateWith(m, sizeof(Tait), &ops);
}
