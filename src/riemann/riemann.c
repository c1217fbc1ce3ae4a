#include <csph/riemann.h>
#include <string.h>

/* Registry of contact solvers; issue 5 adds a shock-impedance variant here. */
static void AcousticSolve(const CsphContactState *l, const CsphContactState *r, PetscReal *P, PetscReal *U) { CsphRiemannAcoustic(l, r, P, U); }

static const CsphRiemann registry[] = {{"acoustic", AcousticSolve, PETSC_FALSE}, {"shock", AcousticSolve, PETSC_TRUE}};
const char *CsphRiemannNames[] = {"acoustic", "shock", NULL};

PetscErrorCode CsphRiemannFromName(const char *name, CsphRiemann *rs)
{
  PetscFunctionBegin;
  for (size_t i = 0; i < sizeof(registry) / sizeof(registry[0]); i++)
    if (!strcmp(name, registry[i].name)) { *rs = registry[i]; PetscFunctionReturn(0); }
  SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "-csph_riemann: unknown contact solver '%s' (choices: acoustic, shock)", name);
}
