/* Johnson-Cook strength (Johnson & Cook, Proc. 7th Int. Symp. Ballistics, 1983, 541):
     Y = (A + B eps_p^n) (1 + C ln(max(rate / rate0, 1))) (1 - T*^m),
     T* = (T - T_room)/(T_melt - T_room) clamped to [0, 1], T = T_room + e / c_p,
   with a constant shear modulus G. The temperature counts all of e as heat: the cold
   compression energy of the EOS is a few per cent of it in a Taylor impact (P ~ 1 GPa,
   P^2/(2 rho K) ~ 4 J/kg against the plastic work ~ 1e4 J/kg), so T is a slight overestimate.
   The rate is the equivalent plastic strain rate of the step (CsphMaterialsAfterStep). */
#include <csph/strength.h>
#include <csph/dim.h>
#include <csph/options.h>

typedef struct {
  PetscReal G, A, B, n, C, m, rate0, Troom, Tmelt, cp;
} JohnsonCook;

static PetscReal Temperature(const CsphStrength *s, const CsphStrengthState *q)
{
  const JohnsonCook *d = (const JohnsonCook *)s->data;
  return d->Troom + PetscMax(q->e, 0.0) / d->cp;
}

static void Moduli(const CsphStrength *s, const CsphStrengthState *q, PetscReal *G, PetscReal *Y)
{
  const JohnsonCook *d  = (const JohnsonCook *)s->data;
  const PetscReal    Ts = PetscMin(PetscMax((Temperature(s, q) - d->Troom) / (d->Tmelt - d->Troom), 0.0), 1.0);
  const PetscReal    r  = PetscMax(q->rate / d->rate0, 1.0);
  *G                    = d->G;
  *Y                    = (d->A + d->B * PetscPowReal(PetscMax(q->epsp, 0.0), d->n)) * (1.0 + d->C * PetscLogReal(r)) *
       (1.0 - PetscPowReal(Ts, d->m));
}

static PetscErrorCode SetFromOptions(PetscOptionItems *PetscOptionsObject, CsphStrength *s, const char *material)
{
  JohnsonCook *d = (JohnsonCook *)s->data;
  char         opt[128];
  struct {
    const char *key, *help;
    PetscReal   def, *v;
  } p[] = {
    /* defaults: 4340 steel (Johnson & Cook 1983; G, c_p as in docs/materials.md) */
    {"shear_modulus", "Johnson-Cook: shear modulus G", 77.5e9, &d->G},
    {"jc_A", "Johnson-Cook: yield stress A", 792e6, &d->A},
    {"jc_B", "Johnson-Cook: hardening modulus B", 510e6, &d->B},
    {"jc_n", "Johnson-Cook: hardening exponent n", 0.26, &d->n},
    {"jc_C", "Johnson-Cook: strain-rate coefficient C", 0.014, &d->C},
    {"jc_m", "Johnson-Cook: thermal-softening exponent m", 1.03, &d->m},
    {"jc_rate0", "Johnson-Cook: reference strain rate (1/s)", 1.0, &d->rate0},
    {"jc_Troom", "Johnson-Cook: room temperature, the temperature at e = 0 (K)", 298.0, &d->Troom},
    {"jc_Tmelt", "Johnson-Cook: melting temperature (K)", 1793.0, &d->Tmelt},
    {"cp", "Johnson-Cook: specific heat c_p (J/(kg K)), T = T_room + e/c_p", 477.0, &d->cp},
  };

  PetscFunctionBegin;
  for (size_t k = 0; k < sizeof(p) / sizeof(p[0]); k++) {
    PetscCall(PetscSNPrintf(opt, sizeof(opt), "-csph_material_%s_%s", material, p[k].key));
    PetscCall(
      CsphOptionsReal(opt, p[k].help, p[k].def, p[k].v, k == 5 || k == 3 ? CSPH_NONNEGATIVE : CSPH_POSITIVE, NULL));
  }
  CsphRequire(PetscOptionsObject->comm, d->Tmelt > d->Troom, "-csph_material_%s_jc_Tmelt: %g is not above T_room %g",
              material, (double)d->Tmelt, (double)d->Troom);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphStrengthCreate_JohnsonCook(CsphStrength *s)
{
  static const CsphStrengthOps ops = {SetFromOptions, CSPH_NSYM,   PETSC_TRUE,
                                      Moduli,         Temperature, CsphStrengthDestroyData};
  return CsphStrengthCreateWith(s, sizeof(JohnsonCook), &ops);
}
