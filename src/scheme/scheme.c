/* Pair factors f(r_b; r_a) 2 / r_b of docs/method.md's table (eqs. 12-14), registered by name. */
#include <csph/dim.h>
#include <csph/scheme.h>
#include <csph/options.h>

static PetscReal KGeometric(PetscReal ra, PetscReal rb)
{
  return 2.0 / PetscSqrtReal(ra * rb);
}
static PetscReal KArithmetic(PetscReal ra, PetscReal rb)
{
  return 4.0 / (ra + rb);
}
static PetscReal KHarmonic(PetscReal ra, PetscReal rb)
{
  return (ra + rb) / (ra * rb);
}
/* f = 1 (docs/method-notes.md 3): the toroidal volume as it stands; not symmetric. */
static PetscReal KParshikov2000(PetscReal ra, PetscReal rb)
{
  (void)ra;
  return 2.0 / rb;
}
static PetscReal KCartesian(PetscReal ra, PetscReal rb)
{
  (void)ra;
  (void)rb;
  return 2.0;
}

const CsphScheme CsphSchemeCartesian = {CSPH_DIM == 2 ? "planar" : "cartesian", KCartesian, PETSC_TRUE};

#define SCHEME(fname, str, fn, cons) \
  static PetscErrorCode fname(void *obj) \
  { \
    CsphScheme *s   = (CsphScheme *)obj; \
    s->name         = str; \
    s->K            = fn; \
    s->conservative = cons; \
    return 0; \
  }
SCHEME(CreateHarmonic, "harmonic", KHarmonic, PETSC_TRUE)
SCHEME(CreateArithmetic, "arithmetic", KArithmetic, PETSC_TRUE)
SCHEME(CreateGeometric, "geometric", KGeometric, PETSC_TRUE)
SCHEME(CreateParshikov2000, "parshikov2000", KParshikov2000, PETSC_FALSE)

PetscFunctionList CsphSchemeList = NULL;

PetscErrorCode CsphSchemeRegisterAll(void)
{
  PetscFunctionBegin;
  if (CsphSchemeList) PetscFunctionReturn(0);
  PetscCall(CsphRegister(&CsphSchemeList, "harmonic", CreateHarmonic));
  PetscCall(CsphRegister(&CsphSchemeList, "arithmetic", CreateArithmetic));
  PetscCall(CsphRegister(&CsphSchemeList, "geometric", CreateGeometric));
  PetscCall(CsphRegister(&CsphSchemeList, "parshikov2000", CreateParshikov2000));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSchemeFromName(MPI_Comm comm, const char *name, CsphScheme *s)
{
  PetscFunctionBegin;
  PetscCall(CsphSchemeRegisterAll());
  PetscCall(CsphRegistryCreate(comm, CsphSchemeList, "-csph_scheme", name, s));
  PetscFunctionReturn(0);
}
