/* Contact (Riemann) solvers between two particles along their line of centres.
   Convention (method.md sec. 4): l is particle a, r is particle b, velocities are projected on
   e_ba, the unit vector from a to b. The solver returns the contact velocity U* (along e_ba)
   and the contact pressure P*. */
#ifndef CSPH_RIEMANN_H
#define CSPH_RIEMANN_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
  PetscReal P; /* pressure */
  PetscReal U; /* velocity projected on e_ba */
  PetscReal Z; /* acoustic impedance rho c */
} CsphContactState;

typedef void (*CsphRiemannFn)(const CsphContactState *l, const CsphContactState *r, PetscReal *Pstar, PetscReal *Ustar);

typedef struct {
  const char   *name;
  CsphRiemannFn solve;
  PetscBool     shock; /* impedance Z = rho (c + s max(U_l - U_r, 0)) in compression */
} CsphRiemann;

/* Shock impedance (method.md sec. 4): in compression the acoustic impedance rho c is raised by
   rho s |dU|, the linear Us-up shock relation, so strong shocks get a contact pressure close
   to the two-shock solution instead of the acoustic underestimate. */
static inline void CsphShockImpedance(CsphContactState *l, CsphContactState *r, PetscReal rhol, PetscReal rhor, PetscReal s)
{
  const PetscReal du = l->U - r->U;
  if (du > 0) {
    l->Z += rhol * s * du;
    r->Z += rhor * s * du;
  }
}

/* Acoustic solution (method.md sec. 4):
   U* = (U_l Z_l + U_r Z_r + P_l - P_r)/(Z_l + Z_r),
   P* = (P_r Z_l + P_l Z_r - Z_l Z_r (U_r - U_l))/(Z_l + Z_r). */
static inline void CsphRiemannAcoustic(const CsphContactState *l, const CsphContactState *r, PetscReal *Pstar, PetscReal *Ustar)
{
  if (!(l->Z + r->Z > 0)) { /* both sides cold (c = 0, e.g. Noh's initial state): no wave */
    *Ustar = 0.5 * (l->U + r->U);
    *Pstar = 0.5 * (l->P + r->P);
    return;
  }
  PetscReal iz = 1.0 / (l->Z + r->Z);
  *Ustar       = (l->U * l->Z + r->U * r->Z + (l->P - r->P)) * iz;
  *Pstar       = (r->P * l->Z + l->P * r->Z - l->Z * r->Z * (r->U - l->U)) * iz;
}

PETSC_EXTERN PetscErrorCode CsphRiemannFromName(const char *name, CsphRiemann *rs);
PETSC_EXTERN const char    *CsphRiemannNames[];

#ifdef __cplusplus
}
#endif
#endif
