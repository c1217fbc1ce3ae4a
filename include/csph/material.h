/* The materials of a scene (-csph_materials a,b,...) and the table of interactions between each
   pair of them, looked up by the pair loop: whether MUSCL reconstructs across the pair and the
   floor of its contact pressure. */
#ifndef CSPH_MATERIAL_H
#define CSPH_MATERIAL_H
#include <csph/eos.h>
#include <csph/strength.h>
#include <csph/state.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_MAX_MATERIALS 16

typedef struct {
  /* MUSCL across the pair: only within one material (the two sides of an interface belong to
     different equations of state; multi-material Godunov practice keeps such pairs first order) */
  PetscBool reconstruct;
  /* floor of the contact pressure: the material's lowest pressure (a gas cannot carry the
     tension of the acoustic P* in a strong rarefaction); between two materials 0, so bodies
     that met by impact separate again instead of sticking */
  PetscReal pfloor;
} CsphMaterialPair;

typedef struct {
  PetscInt         nmat;
  CsphMaterial     mat[CSPH_MAX_MATERIALS];
  CsphStrength     strength[CSPH_MAX_MATERIALS];
  PetscReal        pmin[CSPH_MAX_MATERIALS];                      /* ops.pmin of each */
  PetscReal        shock_s[CSPH_MAX_MATERIALS];                   /* slope of the two-shock impedance of each */
  CsphMaterialPair pair[CSPH_MAX_MATERIALS * CSPH_MAX_MATERIALS]; /* [a * CSPH_MAX_MATERIALS + b] */
} CsphMaterials;

/* -csph_materials and each -csph_material_<name>_*; shock_s > 0 overrides every material's slope */
PETSC_EXTERN PetscErrorCode CsphMaterialsSetFromOptions(MPI_Comm comm, PetscReal shock_s, CsphMaterials *m);
PETSC_EXTERN PetscErrorCode CsphMaterialsDestroy(CsphMaterials *m);
/* What the state must carry for these materials (stress slots only if some material has strength) */
PETSC_EXTERN void CsphMaterialsStateNeeds(const CsphMaterials *m, CsphStateNeeds *needs);
/* index of a material by name, or a one-line error naming opt */
PETSC_EXTERN PetscErrorCode CsphMaterialsFind(MPI_Comm comm, const CsphMaterials *m, const char *opt, const char *name,
                                              PetscInt *k);

#ifdef __cplusplus
}
#endif
#endif
