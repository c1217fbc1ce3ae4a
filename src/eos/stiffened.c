/* Stiffened gas (ideal gas: p_inf = 0): P = (gamma - 1) rho e - gamma p_inf,
   c^2 = gamma (P + p_inf) / rho; e < 0 for the ideal gas gives c^2 < 0 (c = -1). */
#include <csph/eos.h>
#include <csph/options.h>

typedef struct {
  PetscReal gamma; /* adiabatic exponent */
  PetscReal pinf;  /* stiffened-gas constant (0: ideal gas) */
} Stiffened;

static void Eval(const CsphMaterial *m, PetscInt n, const PetscInt *idx, const PetscReal *rho, const PetscReal *e,
                 const PetscReal *rhomax, PetscReal *P, PetscReal *c)
{
  (void)rhomax;
  const Stiffened *d = (const Stiffened *)m->data;
  const PetscReal  g = d->gamma, gm1 = g - 1.0, pinf = d->pinf;
  for (PetscInt k = 0; k < n; k++) {
    PetscInt  i  = idx[k];
    PetscReal p  = gm1 * rho[i] * e[i] - g * pinf;
    PetscReal c2 = g * (p + pinf) / rho[i];
    P[i]         = p;
    c[i]         = c2 >= 0 ? PetscSqrtReal(c2) : -1.0;
  }
}

static PetscReal Energy(const CsphMaterial *m, PetscReal rho, PetscReal P)
{
  const Stiffened *d = (const Stiffened *)m->data;
  return (P + d->gamma * d->pinf) / ((d->gamma - 1.0) * rho);
}

static PetscReal Pmin(const CsphMaterial *m)
{
  return -((const Stiffened *)m->data)->pinf;
}

/* the strong-shock limit of the gamma-law (and stiffened-gas) Hugoniot: two cold streams meeting
   at +-u get P* = rho (gamma + 1) u^2 / 2 exactly */
static PetscReal ShockSlope(const CsphMaterial *m)
{
  return 0.5 * (((const Stiffened *)m->data)->gamma + 1.0);
}

static PetscErrorCode Gamma(PetscOptionItems *PetscOptionsObject, CsphMaterial *m)
{
  Stiffened *d = (Stiffened *)m->data;

  PetscFunctionBegin;
  PetscCall(CsphMaterialReal(m, "gamma", "Adiabatic exponent", 1.4, &d->gamma,
                             CSPH_RANGE(1.0, PETSC_MAX_REAL, PETSC_TRUE, PETSC_FALSE)));
  PetscFunctionReturn(0);
}

static PetscErrorCode SetFromOptionsStiffened(PetscOptionItems *PetscOptionsObject, CsphMaterial *m)
{
  Stiffened *d = (Stiffened *)m->data;

  PetscFunctionBegin;
  PetscCall(Gamma(PetscOptionsObject, m));
  PetscCall(CsphMaterialReal(m, "pinf", "Stiffened-gas pressure constant p_inf", 0.0, &d->pinf, CSPH_NONNEGATIVE));
  PetscFunctionReturn(0);
}

static PetscErrorCode Create(CsphMaterial *m, PetscErrorCode (*setfromoptions)(PetscOptionItems *, CsphMaterial *))
{
  const CsphEOSOps ops = {setfromoptions, Eval, Energy, Pmin, ShockSlope, CsphEOSDestroyData, PETSC_FALSE};

  PetscFunctionBegin;
  PetscCall(CsphEOSCreateWith(m, sizeof(Stiffened), &ops));
  ((Stiffened *)m->data)->gamma = 1.4;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphEOSCreate_Ideal(CsphMaterial *m)
{
  return Create(m, Gamma);
}
PetscErrorCode CsphEOSCreate_Stiffened(CsphMaterial *m)
{
  return Create(m, SetFromOptionsStiffened);
}
