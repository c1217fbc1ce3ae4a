#include <csph/scheme.h>
#include <string.h>

const char *CsphGeometryNames[] = {"planar", "axisymmetric", NULL};

/* Pair factors f(r_b; r_a) 2 / r_b of method.md's table (eqs. 12-14). */
static PetscReal KGeometric(PetscReal ra, PetscReal rb) { return 2.0 / PetscSqrtReal(ra * rb); }
static PetscReal KArithmetic(PetscReal ra, PetscReal rb) { return 4.0 / (ra + rb); }
static PetscReal KHarmonic(PetscReal ra, PetscReal rb) { return (ra + rb) / (ra * rb); }
/* f = 1 (docs/method-notes.md): the toroidal volume as it stands; not symmetric. */
static PetscReal KParshikov2000(PetscReal ra, PetscReal rb) { (void)ra; return 2.0 / rb; }
static PetscReal KPlanar(PetscReal ra, PetscReal rb) { (void)ra; (void)rb; return 2.0; }

static const CsphScheme registry[] = {
  {"harmonic", KHarmonic, PETSC_TRUE},
  {"arithmetic", KArithmetic, PETSC_TRUE},
  {"geometric", KGeometric, PETSC_TRUE},
  {"parshikov2000", KParshikov2000, PETSC_FALSE},
};
const char      *CsphSchemeNames[] = {"harmonic", "arithmetic", "geometric", "parshikov2000", NULL};
const CsphScheme CsphSchemePlanar  = {"planar", KPlanar, PETSC_TRUE};

PetscErrorCode CsphSchemeFromName(const char *name, CsphScheme *s)
{
  PetscFunctionBegin;
  for (size_t i = 0; i < sizeof(registry) / sizeof(registry[0]); i++)
    if (!strcmp(name, registry[i].name)) { *s = registry[i]; PetscFunctionReturn(0); }
  SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "-csph_scheme: unknown scheme '%s' (choices: harmonic, arithmetic, geometric, parshikov2000)", name);
}
