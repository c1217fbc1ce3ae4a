/* Mie-Grüneisen with a linear Us-Up Hugoniot as the reference curve (docs/materials.md):
   eta = 1 - rho0/rho, P_H = rho0 c0^2 eta / (1 - s eta)^2, e_H = P_H eta / (2 rho0) (the Rayleigh
   line from the state at rest, P = 0, e = 0), Gamma rho = Gamma0 rho0, so
   P(rho, e) = P_H + Gamma0 rho0 (e - e_H),
   c^2 = dP/drho|_e + P/rho^2 dP/de|_rho = rho0/rho^2 (P_H' - Gamma0 rho0 e_H') + Gamma0 rho0 P/rho^2,
   ' = d/deta, P_H' = rho0 c0^2 (1 + s eta)/(1 - s eta)^3, e_H' = (P_H + eta P_H')/(2 rho0).
   In tension (eta < 0) the reference is the linear P_H = rho0 c0^2 eta (the s -> 0 limit; the Us-Up
   fit says nothing there). The Hugoniot has a pole at eta = 1/s; beyond eta_max = 0.9/s (steel:
   rho = 3.1 rho0, far above any impact here) P_H continues along its tangent at eta_max, so P and c
   stay finite. The pressure is held at the cut-off -csph_material_<name>_pcut (a negative spall
   pressure, default -rho0 c0^2/100) below it: a cap, not a failure, as for the Tait liquid. A
   held state (a spalled, fragmenting material) has no stiffness of its own, and the formula is
   meaningless there: it turns negative in a strong hot expansion and grows as 1/rho in a cold
   one (the splash of the perforation case, rho = 0.04-0.23 rho0: c^2 < 0, or c = 3.7e5 m/s,
   which cut the time step sevenfold); its c is c0, which keeps the contact impedance and the
   step of the fragments at the material's own scale. A state with c^2 <= 0 is inadmissible
   (c = -1). The two-shock impedance
   takes the material's own s. */
#include <csph/eos.h>
#include <csph/options.h>

typedef struct {
  PetscReal rho0, c0, s, g0, pcut;
} MieGruneisen;

/* the reference curve and its eta-derivatives */
static void Reference(const MieGruneisen *d, PetscReal eta, PetscReal *PH, PetscReal *dPH, PetscReal *eH,
                      PetscReal *deH)
{
  const PetscReal K = d->rho0 * d->c0 * d->c0, emax = 0.9 / d->s;
  if (eta < 0) {
    *PH  = K * eta;
    *dPH = K;
  } else {
    const PetscReal x = PetscMin(eta, emax), den = 1.0 - d->s * x;
    const PetscReal P0 = K * x / (den * den), dP0 = K * (1.0 + d->s * x) / (den * den * den);
    *PH  = P0 + dP0 * (eta - x); /* the tangent beyond eta_max */
    *dPH = dP0;
  }
  *eH  = *PH * eta / (2.0 * d->rho0);
  *deH = (*PH + eta * *dPH) / (2.0 * d->rho0);
}

static void Eval(const CsphMaterial *m, PetscInt n, const PetscInt *idx, const PetscReal *rho, const PetscReal *e,
                 const PetscReal *rhomax, PetscReal *P, PetscReal *c)
{
  (void)rhomax;
  const MieGruneisen *d = (const MieGruneisen *)m->data;
  const PetscReal     G = d->g0 * d->rho0;
  for (PetscInt k = 0; k < n; k++) {
    const PetscInt  i   = idx[k];
    const PetscReal eta = 1.0 - d->rho0 / rho[i];
    PetscReal       PH, dPH, eH, deH;
    Reference(d, eta, &PH, &dPH, &eH, &deH);
    const PetscReal p  = PH + G * (e[i] - eH);
    const PetscReal c2 = p > d->pcut ? (d->rho0 * (dPH - G * deH) + G * p) / (rho[i] * rho[i]) : d->c0 * d->c0;
    P[i]               = PetscMax(p, d->pcut);
    c[i]               = c2 > 0 ? PetscSqrtReal(c2) : -1.0;
  }
}

static PetscReal Energy(const CsphMaterial *m, PetscReal rho, PetscReal P)
{
  const MieGruneisen *d = (const MieGruneisen *)m->data;
  PetscReal           PH, dPH, eH, deH;
  Reference(d, 1.0 - d->rho0 / rho, &PH, &dPH, &eH, &deH);
  return eH + (P - PH) / (d->g0 * d->rho0);
}

static PetscReal Pmin(const CsphMaterial *m)
{
  return ((const MieGruneisen *)m->data)->pcut;
}
static PetscReal ShockSlope(const CsphMaterial *m)
{
  return ((const MieGruneisen *)m->data)->s;
}

static PetscErrorCode SetFromOptions(PetscOptionItems *PetscOptionsObject, CsphMaterial *m)
{
  MieGruneisen *d = (MieGruneisen *)m->data;

  PetscFunctionBegin;
  /* defaults: 4340 steel, Steinberg UCRL-MA-106439 (1991) */
  PetscCall(CsphMaterialReal(m, "rho0", "Mie-Grueneisen: reference density", 7810.0, &d->rho0, CSPH_POSITIVE));
  PetscCall(
    CsphMaterialReal(m, "c0", "Mie-Grueneisen: bulk sound speed c0 of Us = c0 + s Up", 4578.0, &d->c0, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "s", "Mie-Grueneisen: Hugoniot slope s of Us = c0 + s Up", 1.33, &d->s, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "Gamma0", "Mie-Grueneisen: Grueneisen coefficient Gamma0 (Gamma rho = Gamma0 rho0)",
                             1.67, &d->g0, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(
    m, "pcut", "Mie-Grueneisen: lowest (spall, tension) pressure, <= 0 (default -rho0 c0^2/100)",
    -0.01 * d->rho0 * d->c0 * d->c0, &d->pcut, CSPH_RANGE(-PETSC_MAX_REAL, 0.0, PETSC_FALSE, PETSC_FALSE)));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphEOSCreate_MieGruneisen(CsphMaterial *m)
{
  static const CsphEOSOps ops = {SetFromOptions, Eval, Energy, Pmin, ShockSlope, CsphEOSDestroyData, PETSC_FALSE};
  return CsphEOSCreateWith(m, sizeof(MieGruneisen), &ops);
}
