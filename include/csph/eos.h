/* Equations of state. Evaluated over index lists of one material at a time, so the dispatch
   costs once per material per RHS, not once per particle. */
#ifndef CSPH_EOS_H
#define CSPH_EOS_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_MAX_MATERIALS 16
#define CSPH_NAME_LEN 64

typedef struct CsphMaterial CsphMaterial;

typedef struct {
  const char *name;
  /* P and c from rho and specific internal energy e, for the n particles idx[0..n) */
  void (*eval)(const CsphMaterial *m, PetscInt n, const PetscInt *idx, const PetscReal *rho, const PetscReal *e, PetscReal *P, PetscReal *c);
  /* specific internal energy from rho and P (initial conditions) */
  PetscReal (*energy)(const CsphMaterial *m, PetscReal rho, PetscReal P);
} CsphEOS;

struct CsphMaterial {
  char           name[CSPH_NAME_LEN];
  const CsphEOS *eos;
  PetscReal      gamma; /* adiabatic exponent */
  PetscReal      pinf;  /* stiffened-gas constant (0: ideal gas) */
};

PETSC_EXTERN PetscErrorCode CsphEOSFromName(const char *name, const CsphEOS **eos);
PETSC_EXTERN const char    *CsphEOSNames[];
/* Reads -csph_material_<name>_* options; names the option on a bad value. */
PETSC_EXTERN PetscErrorCode CsphMaterialSetFromOptions(PetscOptionItems *PetscOptionsObject, CsphMaterial *m, const char *name);
/* Scalar convenience for tests and set-up */
PETSC_EXTERN void CsphMaterialEval(const CsphMaterial *m, PetscReal rho, PetscReal e, PetscReal *P, PetscReal *c);

#ifdef __cplusplus
}
#endif
#endif
