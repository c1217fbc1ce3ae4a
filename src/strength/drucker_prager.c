/* Drucker-Prager yield for a granular material (sand; docs/materials.md, docs/method-notes.md 15):
   the von Mises stress sqrt(3 J2) is bounded by Y(P) = min(A + B P, Y_max), P >= 0, matched to the
   Mohr-Coulomb cone on its compression meridian (friction angle phi, cohesion k):
   B = 6 sin(phi) / (3 - sin(phi)), A = 6 k cos(phi) / (3 - sin(phi)) (Chen & Mizuno, Nonlinear
   Analysis in Soil Mechanics, 1990, ch. 5). With no cohesion a sand at P = 0 has Y = 0: the return
   removes its deviator, so it carries no tension and no shear when it is not confined. The return
   is radial at fixed P (no dilatancy: the compaction EOS owns the volume). The shear modulus follows
   the EOS's bulk modulus K = rho c^2 through a Poisson ratio nu, G = 3 K (1 - 2 nu) / (2 (1 + nu)),
   so a loose sand is soft and a compacted one stiff, as its measured moduli are. */
#include <csph/strength.h>
#include <csph/dim.h>
#include <csph/options.h>

typedef struct {
  PetscReal A, B, Ymax, nu;
} DruckerPrager;

static void Moduli(const CsphStrength *s, const CsphStrengthState *q, PetscReal *G, PetscReal *Y)
{
  const DruckerPrager *d = (const DruckerPrager *)s->data;
  *G                     = 1.5 * PetscMax(q->K, 0.0) * (1.0 - 2.0 * d->nu) / (1.0 + d->nu);
  *Y                     = PetscMin(d->A + d->B * PetscMax(q->P, 0.0), d->Ymax);
}

static PetscErrorCode SetFromOptions(PetscOptionItems *PetscOptionsObject, CsphStrength *s, const char *material)
{
  DruckerPrager *d = (DruckerPrager *)s->data;
  char           opt[128];
  PetscReal      phi = 30.0, k = 0.0;

  PetscFunctionBegin;
  PetscCall(CsphStrengthRequired(PetscOptionsObject, material, "friction_angle",
                                 "Drucker-Prager: friction angle phi (degrees)", &phi));
  CsphRequire(PetscOptionsObject->comm, phi < 90.0, "-csph_material_%s_friction_angle: %g is not below 90 degrees",
              material, (double)phi);
  d->nu = 0.3;
  PetscCall(CsphStrengthRequired(PetscOptionsObject, material, "poisson", "Drucker-Prager: Poisson ratio nu (G from K)",
                                 &d->nu));
  CsphRequire(PetscOptionsObject->comm, d->nu < 0.5, "-csph_material_%s_poisson: %g is not below 0.5", material,
              (double)d->nu);
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_cohesion", material));
  PetscCall(CsphOptionsReal(opt, "Drucker-Prager: cohesion k (Pa)", k, &k, CSPH_NONNEGATIVE, NULL));
  d->Ymax = 0.0;
  PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_yield_max", material));
  PetscCall(CsphOptionsReal(opt, "Drucker-Prager: largest yield stress (Pa; 0: no cap)", d->Ymax, &d->Ymax,
                            CSPH_NONNEGATIVE, NULL));
  if (d->Ymax == 0.0) d->Ymax = PETSC_MAX_REAL;
  const PetscReal sn = PetscSinReal(phi * PETSC_PI / 180.0), cs = PetscCosReal(phi * PETSC_PI / 180.0);
  d->B = 6.0 * sn / (3.0 - sn);
  d->A = 6.0 * k * cs / (3.0 - sn);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphStrengthCreate_DruckerPrager(CsphStrength *s)
{
  static const CsphStrengthOps ops = {SetFromOptions, CSPH_NSYM, PETSC_TRUE, Moduli, NULL, CsphStrengthDestroyData};
  return CsphStrengthCreateWith(s, sizeof(DruckerPrager), &ops);
}
