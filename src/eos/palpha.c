/* Porous compaction (sand): a P-alpha crush curve (Herrmann, J. Appl. Phys. 40 (1969) 2490; the
   quadratic form of Carroll & Holt, J. Appl. Phys. 43 (1972) 759) in the energy-independent,
   loading/unloading form of a compaction EOS (Laine & Sandvik 2001; docs/materials.md "Sand";
   docs/method-notes.md 15). Grains of density rho_s0 and bulk modulus K_s = rho_s0 c_s^2 make a
   loose packing of density rho0, distension alpha0 = rho_s0 / rho0.
   - Elastic at first: P = c_e^2 (rho - rho0) up to the crush pressure p_e (rho_e = rho0 + p_e/c_e^2).
   - Crush curve, p_e <= P <= p_s: rho_c(P) = rho_s(P) / alpha(P), rho_s(P) = rho_s0 (1 + P/K_s),
     alpha(P) = 1 + (alpha_e - 1) ((p_s - P)/(p_s - p_e))^n with alpha_e = rho_s(p_e)/rho_e, so it
     starts where the elastic line ends; beyond p_s the solid: P = K_s (rho/rho_s0 - 1).
   - History: the largest density reached, rho_max (the state's compaction block). At rho >= rho_max
     the state is on the loading curve P_c(rho); below it unloads elastically,
     P = P_c(rho_max) + c_u^2 (rho - rho_max), c_u the sound speed of the distension reached,
     interpolated linearly in alpha from c_e (alpha_e) to c_s (alpha = 1), as in P-alpha codes.
   - No tension: P >= 0 (a separated sand carries nothing). The reported c is c_u at
     max(rho, rho_max): the elastic precursor's speed, an upper bound on the crush curve's chord
     speeds (the CFL speed, the contact impedance; the two-shock slope is 0).
   The internal energy takes the compaction work (irreversible) but does not feed back into P: the
   thermal pressure of sand is left out, as in the compaction EOS. The crush curve is inverted
   (rho -> P) from a table bracket plus Newton steps on the formula, so it is exact to round-off. */
#include <csph/eos.h>
#include <csph/options.h>

#define NTAB 257

typedef struct {
  PetscReal rho0, rhos, cs, ce, pe, ps, n;
  PetscReal Ks, rhoe, alphae, rhoc_s; /* derived */
  PetscReal tabrho[NTAB], tabP[NTAB]; /* the crush curve at NTAB pressures from p_e to p_s */
} PAlpha;

static PetscReal Alpha(const PAlpha *d, PetscReal P)
{
  return 1.0 + (d->alphae - 1.0) * PetscPowReal((d->ps - P) / (d->ps - d->pe), d->n);
}
static PetscReal CrushDensity(const PAlpha *d, PetscReal P)
{
  return d->rhos * (1.0 + P / d->Ks) / Alpha(d, P);
}
static PetscReal CrushSlope(const PAlpha *d, PetscReal P) /* d rho_c / dP */
{
  const PetscReal a = Alpha(d, P), q = (d->ps - P) / (d->ps - d->pe);
  const PetscReal da = -d->n * (d->alphae - 1.0) * PetscPowReal(q, d->n - 1.0) / (d->ps - d->pe);
  return d->rhos / (d->Ks * a) - d->rhos * (1.0 + P / d->Ks) * da / (a * a);
}

/* pressure on the loading curve and the distension there */
static void Loading(const PAlpha *d, PetscReal rho, PetscReal *P, PetscReal *alpha)
{
  if (rho <= d->rhoe) {
    *P     = d->ce * d->ce * (rho - d->rho0);
    *alpha = d->alphae;
  } else if (rho >= d->rhoc_s) {
    *P     = d->Ks * (rho / d->rhos - 1.0);
    *alpha = 1.0;
  } else {
    PetscInt lo = 0, hi = NTAB - 1;
    while (hi - lo > 1) {
      const PetscInt mid = (lo + hi) / 2;
      if (d->tabrho[mid] <= rho) lo = mid;
      else hi = mid;
    }
    PetscReal p = d->tabP[lo] + (d->tabP[hi] - d->tabP[lo]) * (rho - d->tabrho[lo]) / (d->tabrho[hi] - d->tabrho[lo]);
    for (int it = 0; it < 3; it++)
      p = PetscMin(PetscMax(p - (CrushDensity(d, p) - rho) / CrushSlope(d, p), d->pe), d->ps);
    *P     = p;
    *alpha = Alpha(d, p);
  }
}

static PetscReal SoundSpeed(const PAlpha *d, PetscReal alpha)
{
  return d->cs + (d->ce - d->cs) * (alpha - 1.0) / (d->alphae - 1.0);
}

static void Eval(const CsphMaterial *m, PetscInt n, const PetscInt *idx, const PetscReal *rho, const PetscReal *e,
                 const PetscReal *rhomax, PetscReal *P, PetscReal *c)
{
  const PAlpha *d = (const PAlpha *)m->data;
  (void)e;
  for (PetscInt k = 0; k < n; k++) {
    const PetscInt  i  = idx[k];
    const PetscReal rm = PetscMax(rho[i], rhomax[i]);
    PetscReal       Pm, alpha;
    Loading(d, rm, &Pm, &alpha);
    const PetscReal cu = SoundSpeed(d, alpha);
    P[i]               = PetscMax(Pm + cu * cu * (rho[i] - rm), 0.0);
    c[i]               = cu;
  }
}

static PetscReal Zero(const CsphMaterial *m)
{
  (void)m;
  return 0.0;
}

static PetscErrorCode SetFromOptions(PetscOptionItems *PetscOptionsObject, CsphMaterial *m)
{
  PAlpha *d = (PAlpha *)m->data;

  PetscFunctionBegin;
  /* densities: docs/materials.md (Laine & Sandvik's dry sand); grains: quartz, K = 36.6 GPa (Mavko,
     Mukerji & Dvorkin, The Rock Physics Handbook, 2nd ed. 2009, table 7.1): c_s = (K/rho_s)^(1/2).
     c_e, p_e, p_s: see docs/method-notes.md 15 (a loose dry sand's low-pressure sound speed of a few
     hundred m/s; crushed to grain density by about 0.5-1 GPa) */
  PetscCall(CsphMaterialReal(m, "rho0", "P-alpha: initial (loose) density", 1674.0, &d->rho0, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "rho_solid", "P-alpha: grain density", 2641.0, &d->rhos, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "c_solid", "P-alpha: bulk sound speed of the grains", 3723.0, &d->cs, CSPH_POSITIVE));
  PetscCall(
    CsphMaterialReal(m, "c_porous", "P-alpha: elastic sound speed of the loose packing", 265.0, &d->ce, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "p_crush", "P-alpha: pressure at which crushing starts", 1e6, &d->pe, CSPH_POSITIVE));
  PetscCall(
    CsphMaterialReal(m, "p_solid", "P-alpha: pressure of full compaction (alpha = 1)", 5e8, &d->ps, CSPH_POSITIVE));
  PetscCall(CsphMaterialReal(m, "crush_exponent", "P-alpha: exponent n of the crush curve", 3.0, &d->n,
                             CSPH_RANGE(1.0, PETSC_MAX_REAL, PETSC_FALSE, PETSC_FALSE)));
  d->Ks     = d->rhos * d->cs * d->cs;
  d->rhoe   = d->rho0 + d->pe / (d->ce * d->ce);
  d->alphae = d->rhos * (1.0 + d->pe / d->Ks) / d->rhoe;
  d->rhoc_s = d->rhos * (1.0 + d->ps / d->Ks);
  CsphRequire(PetscOptionsObject->comm, d->ps > d->pe, "-csph_material_%s_p_solid: %g is not above p_crush = %g",
              m->name, (double)d->ps, (double)d->pe);
  CsphRequire(PetscOptionsObject->comm, d->alphae > 1.0 && d->cs > d->ce,
              "-csph_material_%s_rho0: a packing of density %g (sound speed %g) is not looser than its grains (%g, %g)",
              m->name, (double)d->rho0, (double)d->ce, (double)d->rhos, (double)d->cs);
  for (PetscInt k = 0; k < NTAB; k++) {
    const PetscReal q = (PetscReal)k / (NTAB - 1);
    d->tabP[k]        = d->pe + (d->ps - d->pe) * q;
    d->tabrho[k]      = CrushDensity(d, d->tabP[k]);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphEOSCreate_PAlpha(CsphMaterial *m)
{
  static const CsphEOSOps ops = {SetFromOptions,     Eval,      CsphEOSEnergyBarotropic, Zero, Zero,
                                 CsphEOSDestroyData, PETSC_TRUE};
  return CsphEOSCreateWith(m, sizeof(PAlpha), &ops);
}
