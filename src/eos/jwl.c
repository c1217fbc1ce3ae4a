/* JWL (Jones-Wilkins-Lee) detonation products (issue 15, first piece):
   P = A (1 - w/(R1 V)) exp(-R1 V) + B (1 - w/(R2 V)) exp(-R2 V) + w rho e,  V = rho0/rho,
   e the specific internal energy of the products, chemical energy included (an undisturbed charge
   detonated at once has e = E0/rho0, E0 the detonation energy per unit volume). The sound speed
   c^2 = (dP/drho)_e + P/rho^2 (dP/de)_rho, with (dP/drho)_e = -(V/rho) dP/dV + w e and
   (dP/de)_rho = w rho:
   c^2 = -(V/rho) sum_i A_i exp(-R_i V) (w/(R_i V^2) - R_i + w/V) + w e + w P/rho.
   Defaults: TNT (docs/materials.md: Dobratz & Crawford, LLNL Explosives Handbook, UCRL-52997):
   rho0 1630, A 371.21 GPa, B 3.231 GPa, R1 4.15, R2 0.95, w 0.30 (CJ point 21 GPa at D = 6930 m/s:
   the set meets the CJ condition c = D - u to 2e-4, test_units.cpp). Far expanded, P -> w rho e, an
   ideal gas of gamma = 1 + w: its shock slope (gamma + 1)/2 = (2 + w)/2 for the two-shock
   impedance, and the lowest pressure 0. Products appear at once, or by a programmed burn from
   -csph_material_<m>_burn_point at _burn_speed (TNT: D = 6930 m/s, P_CJ = 21 GPa, the same source). */
#include <csph/eos.h>
#include <csph/options.h>

typedef struct {
  PetscReal rho0, A, B, R1, R2, w;
} JWL;

/* the cold (e = 0) part of P and of V dP/dV */
static void Cold(const JWL *d, PetscReal V, PetscReal *Pc, PetscReal *VdP)
{
  const PetscReal e1 = PetscExpReal(-d->R1 * V), e2 = PetscExpReal(-d->R2 * V);
  *Pc  = d->A * (1.0 - d->w / (d->R1 * V)) * e1 + d->B * (1.0 - d->w / (d->R2 * V)) * e2;
  *VdP = V * (d->A * e1 * (d->w / (d->R1 * V * V) - d->R1 + d->w / V) +
              d->B * e2 * (d->w / (d->R2 * V * V) - d->R2 + d->w / V));
}

static void Eval(const CsphMaterial *m, PetscInt n, const PetscInt *idx, const PetscReal *rho, const PetscReal *e,
                 const PetscReal *rhomax, PetscReal *P, PetscReal *c)
{
  (void)rhomax;
  const JWL *d = (const JWL *)m->data;
  for (PetscInt k = 0; k < n; k++) {
    const PetscInt i = idx[k];
    PetscReal      Pc, VdP;
    Cold(d, d->rho0 / rho[i], &Pc, &VdP);
    P[i]               = Pc + d->w * rho[i] * e[i];
    const PetscReal c2 = -VdP / rho[i] + d->w * e[i] + d->w * P[i] / rho[i];
    c[i]               = c2 > 0 ? PetscSqrtReal(c2) : -1.0;
  }
}

static PetscReal Energy(const CsphMaterial *m, PetscReal rho, PetscReal P)
{
  const JWL *d = (const JWL *)m->data;
  PetscReal  Pc, VdP;
  Cold(d, d->rho0 / rho, &Pc, &VdP);
  return (P - Pc) / (d->w * rho);
}

static PetscReal Pmin(const CsphMaterial *m)
{
  (void)m;
  return 0.0;
}
static PetscReal ShockSlope(const CsphMaterial *m)
{
  return 0.5 * (2.0 + ((const JWL *)m->data)->w);
}

static PetscErrorCode SetFromOptions(PetscOptionItems *PetscOptionsObject, CsphMaterial *m)
{
  JWL *d = (JWL *)m->data;

  PetscFunctionBegin;
  PetscCall(CsphMaterialReal(m, "rho0", "JWL: density of the unreacted explosive", 1630.0, &d->rho0, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "A", "JWL: A (Pa)", 3.7121e11, &d->A, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "B", "JWL: B (Pa)", 3.231e9, &d->B, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "R1", "JWL: R1", 4.15, &d->R1, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "R2", "JWL: R2", 0.95, &d->R2, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "omega", "JWL: Grueneisen coefficient omega", 0.30, &d->w, CSPH_POSITIVE));
  PetscCall(CsphMaterialBurnOptions(PetscOptionsObject, m, d->rho0, 6930.0, 21e9));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphEOSCreate_JWL(CsphMaterial *m)
{
  static const CsphEOSOps ops = {SetFromOptions, Eval, Energy, Pmin, ShockSlope, CsphEOSDestroyData, PETSC_FALSE};
  return CsphEOSCreateWith(m, sizeof(JWL), &ops);
}
