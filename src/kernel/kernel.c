#include <csph/kernel.h>
#include <string.h>

const char *CsphKernelNames[] = {"cubic", "wendland2", NULL};

PetscErrorCode CsphKernelFromName(const char *name, CsphKernel *k)
{
  PetscFunctionBegin;
  if (!strcmp(name, "cubic")) {
    k->name = "cubic"; k->type = CSPH_KERNEL_CUBIC; k->sigma = 10.0 / (7.0 * PETSC_PI);
  } else if (!strcmp(name, "wendland2")) {
    k->name = "wendland2"; k->type = CSPH_KERNEL_WENDLAND2; k->sigma = 7.0 / (4.0 * PETSC_PI);
  } else SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "-csph_kernel: unknown kernel '%s' (choices: cubic, wendland2)", name);
  k->support = 2.0;
  PetscFunctionReturn(0);
}
