/* Equations of state: an ops table per material with its own data, registered by name
   (-csph_material_<name>_eos). Evaluated over index lists of one material at a time, so the
   dispatch costs once per material per RHS, not once per particle. */
#ifndef CSPH_EOS_H
#define CSPH_EOS_H
#include <petscsys.h>
#include <csph/options.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_NAME_LEN 64

typedef struct CsphMaterial CsphMaterial;

typedef struct {
  /* reads -csph_material_<name>_* (every option of this EOS, with its default) */
  PetscErrorCode (*setfromoptions)(PetscOptionItems *PetscOptionsObject, CsphMaterial *m);
  /* P and c from rho and specific internal energy e, for the n particles idx[0..n); a state with
     c^2 < 0 is not admissible and returns c = -1 so the caller can stop the run cleanly */
  void (*eval)(const CsphMaterial *m, PetscInt n, const PetscInt *idx, const PetscReal *rho, const PetscReal *e,
               PetscReal *P, PetscReal *c);
  /* specific internal energy from rho and P (initial conditions) */
  PetscReal (*energy)(const CsphMaterial *m, PetscReal rho, PetscReal P);
  /* the lowest pressure the material carries (0 for a gas, -p_inf for a stiffened gas): the
     floor of the contact pressure and of the reconstructed pressures */
  PetscReal (*pmin)(const CsphMaterial *m);
  /* slope s of the shock Hugoniot U_s = c + s u_p, used by the two-shock impedance */
  PetscReal (*shock_slope)(const CsphMaterial *m);
  PetscErrorCode (*destroy)(CsphMaterial *m);
} CsphEOSOps;

struct CsphMaterial {
  char       name[CSPH_NAME_LEN];
  char       eos[CSPH_NAME_LEN]; /* registered name of the EOS */
  CsphEOSOps ops;
  void      *data; /* the EOS's parameters */
};

PETSC_EXTERN PetscFunctionList CsphEOSList;
PETSC_EXTERN PetscErrorCode    CsphEOSRegisterAll(void);
/* The EOS types (one file each in src/eos/): fill m->ops and allocate m->data */
PETSC_EXTERN PetscErrorCode CsphEOSCreate_Ideal(CsphMaterial *m);
PETSC_EXTERN PetscErrorCode CsphEOSCreate_Stiffened(CsphMaterial *m);
PETSC_EXTERN PetscErrorCode CsphEOSCreate_Tait(CsphMaterial *m);
PETSC_EXTERN PetscErrorCode CsphEOSCreate_MieGruneisen(CsphMaterial *m);
PETSC_EXTERN PetscErrorCode CsphEOSCreate_JWL(CsphMaterial *m);

/* The destroy of an EOS whose data is one PetscMalloc'ed block */
PETSC_EXTERN PetscErrorCode CsphEOSDestroyData(CsphMaterial *m);
/* Allocates zeroed data of the given size for m and installs the ops table (the EOS create functions) */
PETSC_EXTERN PetscErrorCode CsphEOSCreateWith(CsphMaterial *m, size_t datasize, const CsphEOSOps *ops);
/* An EOS parameter -csph_material_<name>_<key>, checked against range (inside SetFromOptions) */
PETSC_EXTERN PetscErrorCode CsphMaterialOptionReal(PetscOptionItems *, const CsphMaterial *m, const char *key,
                                                   const char *help, PetscReal def, PetscReal *v, CsphRange range);
#define CsphMaterialReal(m, key, help, def, v, range) \
  CsphMaterialOptionReal(PetscOptionsObject, m, key, help, def, v, range)
/* Scalar convenience for tests and set-up */
PETSC_EXTERN void CsphMaterialEval(const CsphMaterial *m, PetscReal rho, PetscReal e, PetscReal *P, PetscReal *c);

#ifdef __cplusplus
}
#endif
#endif
