/* User-input errors (PETSC_ERR_USER_INPUT) print one line "csph: error: ..." on rank 0 of their
   communicator and no traceback; everything else goes to PETSc's traceback handler. */
#include <csph/error.h>

static PetscErrorCode CsphErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n,
                                       PetscErrorType p, const char *mess, void *ctx)
{
  if (n == CSPH_ERR_INPUT) {
    PetscMPIInt rank = 0;
    if (p == PETSC_ERROR_INITIAL) {
      if (comm != MPI_COMM_NULL && comm != PETSC_COMM_SELF) MPI_Comm_rank(comm, &rank);
      if (rank == 0) fprintf(stderr, "csph: error: %s\n", mess);
    }
    return n;
  }
  return PetscTraceBackErrorHandler(comm, line, fun, file, n, p, mess, ctx);
}

PetscErrorCode CsphErrorHandlerPush(void)
{
  PetscFunctionBegin;
  PetscCall(PetscPushErrorHandler(CsphErrorHandler, NULL));
  PetscFunctionReturn(0);
}
