/* Registry of smoothing kernels (include/csph/kernel.h). */
#include <csph/kernel.h>
#include <csph/options.h>

static PetscErrorCode CreateCubic(void *obj)
{
  CsphKernel *k = (CsphKernel *)obj;
  k->name       = "cubic";
  k->type       = CSPH_KERNEL_CUBIC;
  k->sigma      = CSPH_DIM == 2 ? 10.0 / (7.0 * PETSC_PI) : 1.0 / PETSC_PI;
  k->support    = 2.0;
  return 0;
}

static PetscErrorCode CreateWendland2(void *obj)
{
  CsphKernel *k = (CsphKernel *)obj;
  k->name       = "wendland2";
  k->type       = CSPH_KERNEL_WENDLAND2;
  k->sigma      = CSPH_DIM == 2 ? 7.0 / (4.0 * PETSC_PI) : 21.0 / (16.0 * PETSC_PI);
  k->support    = 2.0;
  return 0;
}

PetscFunctionList CsphKernelList = NULL;

PetscErrorCode CsphKernelRegisterAll(void)
{
  PetscFunctionBegin;
  if (CsphKernelList) PetscFunctionReturn(0);
  PetscCall(CsphRegister(&CsphKernelList, "cubic", CreateCubic));
  PetscCall(CsphRegister(&CsphKernelList, "wendland2", CreateWendland2));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphKernelFromName(MPI_Comm comm, const char *name, CsphKernel *k)
{
  PetscFunctionBegin;
  PetscCall(CsphKernelRegisterAll());
  PetscCall(CsphRegistryCreate(comm, CsphKernelList, "-csph_kernel", name, k));
  PetscFunctionReturn(0);
}
