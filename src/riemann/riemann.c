/* Registry of contact solvers (include/csph/riemann.h). */
#include <csph/riemann.h>
#include <csph/options.h>

static void AcousticSolve(const CsphContactState *l, const CsphContactState *r, PetscReal *P, PetscReal *U)
{
  CsphRiemannAcoustic(l, r, P, U);
}

static PetscErrorCode CreateAcoustic(void *obj)
{
  CsphRiemann *rs = (CsphRiemann *)obj;
  rs->name        = "acoustic";
  rs->solve       = AcousticSolve;
  rs->shock       = PETSC_FALSE;
  rs->acoustic    = PETSC_TRUE;
  return 0;
}

/* the two-shock impedance, then the acoustic formula on the secant impedances */
static PetscErrorCode CreateShock(void *obj)
{
  CsphRiemann *rs = (CsphRiemann *)obj;
  rs->name        = "shock";
  rs->solve       = AcousticSolve;
  rs->shock       = PETSC_TRUE;
  rs->acoustic    = PETSC_TRUE;
  return 0;
}

PetscFunctionList CsphRiemannList = NULL;

PetscErrorCode CsphRiemannRegisterAll(void)
{
  PetscFunctionBegin;
  if (CsphRiemannList) PetscFunctionReturn(0);
  PetscCall(CsphRegister(&CsphRiemannList, "acoustic", CreateAcoustic));
  PetscCall(CsphRegister(&CsphRiemannList, "shock", CreateShock));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphRiemannFromName(MPI_Comm comm, const char *name, CsphRiemann *rs)
{
  PetscFunctionBegin;
  PetscCall(CsphRiemannRegisterAll());
  PetscCall(CsphRegistryCreate(comm, CsphRiemannList, "-csph_riemann", name, rs));
  PetscFunctionReturn(0);
}
