/* Equations of state: an ops table per material with its own data, registered by name
   (-csph_material_<name>_eos). Evaluated over index lists of one material at a time, so the
   dispatch costs once per material per RHS, not once per particle. */
#ifndef CSPH_EOS_H
#define CSPH_EOS_H
#include <petscsys.h>
#include <csph/options.h>
#include <csph/dim.h>
#ifdef __cplusplus
extern "C" {
#endif

#define CSPH_NAME_LEN 64

typedef struct CsphMaterial CsphMaterial;

typedef struct {
  /* reads -csph_material_<name>_* (every option of this EOS, with its default) */
  PetscErrorCode (*setfromoptions)(PetscOptionItems *PetscOptionsObject, CsphMaterial *m);
  /* P and c from rho and specific internal energy e, for the n particles idx[0..n); a state with
     c^2 < 0 is not admissible and returns c = -1 so the caller can stop the run cleanly. rhomax: the
     largest density each particle has reached (read only by a compaction EOS; rho itself in a run
     that carries no compaction history) */
  void (*eval)(const CsphMaterial *m, PetscInt n, const PetscInt *idx, const PetscReal *rho, const PetscReal *e,
               const PetscReal *rhomax, PetscReal *P, PetscReal *c);
  /* specific internal energy from rho and P (initial conditions) */
  PetscReal (*energy)(const CsphMaterial *m, PetscReal rho, PetscReal P);
  /* the lowest pressure the material carries (0 for a gas, -p_inf for a stiffened gas): the
     floor of the contact pressure and of the reconstructed pressures */
  PetscReal (*pmin)(const CsphMaterial *m);
  /* slope s of the shock Hugoniot U_s = c + s u_p, used by the two-shock impedance */
  PetscReal (*shock_slope)(const CsphMaterial *m);
  PetscErrorCode (*destroy)(CsphMaterial *m);
  /* whether P depends on the compaction history (the state then carries its compaction block) */
  PetscBool compaction;
} CsphEOSOps;

/* How an explosive's products appear (set by its EOS's options; docs/method-notes.md 14): inert (not
   an explosive), at once (the whole charge is products of the unreacted density and the detonation
   energy at t = 0), or a programmed burn: a front spreading from a point (or a plane normal to axis
   `plane`) at the detonation speed D lights each particle at t_l = |x0 - point| / D (x0 its initial
   position), and its pressure is F P_eos with the burn fraction
   F = max((t - t_l) D / (width h), (1 - V) / (1 - V_CJ)) clipped to [0, 1], V = rho0 / rho: the
   second term (Wilkins' beta burn) burns what the front compresses before its light time, so that
   the charge never carries a compression no pressure resists; V_CJ = 1 - P_CJ / (rho0 D^2). */
typedef enum { CSPH_BURN_INERT = 0, CSPH_BURN_INSTANT = 1, CSPH_BURN_PROGRAMMED = 2 } CsphBurnMode;
typedef struct {
  CsphBurnMode mode;
  PetscReal    point[CSPH_DIM], speed, width, vcj;
  PetscInt     plane; /* -1: a point */
} CsphBurn;

struct CsphMaterial {
  char       name[CSPH_NAME_LEN];
  char       eos[CSPH_NAME_LEN]; /* registered name of the EOS */
  CsphEOSOps ops;
  void      *data; /* the EOS's parameters */
  CsphBurn   burn;
};

/* Burn fraction F at time t of a particle lit at t_l with smoothing length h and V = rho0/rho (programmed burn) */
static inline PetscReal CsphBurnFraction(const CsphBurn *b, PetscReal t, PetscReal tl, PetscReal h, PetscReal V)
{
  const PetscReal Ft = (t - tl) * b->speed / (b->width * h), Fv = (1.0 - V) / (1.0 - b->vcj);
  const PetscReal F = Ft > Fv ? Ft : Fv;
  return F < 0 ? 0.0 : (F > 1 ? 1.0 : F);
}

PETSC_EXTERN PetscFunctionList CsphEOSList;
PETSC_EXTERN PetscErrorCode    CsphEOSRegisterAll(void);
/* The EOS types (one file each in src/eos/): fill m->ops and allocate m->data */
PETSC_EXTERN PetscErrorCode CsphEOSCreate_Ideal(CsphMaterial *m);
PETSC_EXTERN PetscErrorCode CsphEOSCreate_Stiffened(CsphMaterial *m);
PETSC_EXTERN PetscErrorCode CsphEOSCreate_Tait(CsphMaterial *m);
PETSC_EXTERN PetscErrorCode CsphEOSCreate_MieGruneisen(CsphMaterial *m);
PETSC_EXTERN PetscErrorCode CsphEOSCreate_JWL(CsphMaterial *m);
PETSC_EXTERN PetscErrorCode CsphEOSCreate_PAlpha(CsphMaterial *m);

/* The energy op of a barotropic EOS (P does not depend on e): the internal energy starts at 0 */
PETSC_EXTERN PetscReal CsphEOSEnergyBarotropic(const CsphMaterial *m, PetscReal rho, PetscReal P);
/* The destroy of an EOS whose data is one PetscMalloc'ed block */
PETSC_EXTERN PetscErrorCode CsphEOSDestroyData(CsphMaterial *m);
/* Allocates zeroed data of the given size for m and installs the ops table (the EOS create functions) */
PETSC_EXTERN PetscErrorCode CsphEOSCreateWith(CsphMaterial *m, size_t datasize, const CsphEOSOps *ops);
/* An EOS parameter -csph_material_<name>_<key>, checked against range (inside SetFromOptions) */
PETSC_EXTERN PetscErrorCode CsphMaterialOptionReal(PetscOptionItems *, const CsphMaterial *m, const char *key,
                                                   const char *help, PetscReal def, PetscReal *v, CsphRange range);
#define CsphMaterialReal(m, key, help, def, v, range) \
  CsphMaterialOptionReal(PetscOptionsObject, m, key, help, def, v, range)
/* An explosive's -csph_material_<name>_burn_point, _burn_plane, _burn_speed, _burn_pcj (defaults D, P_CJ),
   _burn_width: a programmed burn if the point is given, else products at once (inside SetFromOptions;
   rho0 the unreacted density) */
PETSC_EXTERN PetscErrorCode CsphMaterialBurnOptions(PetscOptionItems *, CsphMaterial *m, PetscReal rho0, PetscReal D,
                                                    PetscReal Pcj);
/* Scalar convenience for tests and set-up (a compaction EOS: on its loading curve, rhomax = rho) */
PETSC_EXTERN void CsphMaterialEval(const CsphMaterial *m, PetscReal rho, PetscReal e, PetscReal *P, PetscReal *c);

#ifdef __cplusplus
}
#endif
#endif
