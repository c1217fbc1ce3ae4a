/* Registry of strength models (include/csph/strength.h). */
#include <csph/strength.h>
#include <csph/options.h>

PetscFunctionList CsphStrengthList = NULL;

PetscErrorCode CsphStrengthRegisterAll(void)
{
  PetscFunctionBegin;
  if (CsphStrengthList) PetscFunctionReturn(0);
  PetscCall(CsphRegister(&CsphStrengthList, "none", CsphStrengthCreate_None));
  PetscFunctionReturn(0);
}
