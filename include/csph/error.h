/* Errors. Bad input is a one-line "csph: error: <msg>" and exit code 2 (CsphInputError, with
   PETSc's own code PETSC_ERR_USER_INPUT); a failed run is reported by the time loop and exits 3;
   anything else is a PETSc traceback. */
#ifndef CSPH_ERROR_H
#define CSPH_ERROR_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_ERR_INPUT            PETSC_ERR_USER_INPUT
#define CsphInputError(comm, ...) SETERRQ(comm, CSPH_ERR_INPUT, __VA_ARGS__)

/* Installs the handler that prints input errors as one line (on rank 0 of their communicator). */
PETSC_EXTERN PetscErrorCode CsphErrorHandlerPush(void);

#ifdef __cplusplus
}
#endif
#endif
