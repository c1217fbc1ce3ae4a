/* Contact (Riemann) solvers between two particles along their line of centres.
   Convention (docs/method.md sec. 4): l is particle a, r is particle b, velocities are projected on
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
  PetscBool     shock;    /* two-shock impedance first (CsphShockImpedance) */
  PetscBool     acoustic; /* solve is CsphRiemannAcoustic: the pair loop inlines it */
} CsphRiemann;

/* Impedance sums below this count as zero (both sides cold): far below any impedance in any
   unit system, and 1/(Z_l + Z_r) of a denormal sum would overflow. */
#define CSPH_Z_TINY 1e-200

/* Shock impedance (docs/method.md sec. 4: Z = rho (c + s |dU|)), solved consistently as in the
   two-shock solver of Dukowicz (J. Comput. Phys. 61 (1985) 119): each side's wave obeys
   P* = P_k + rho_k (c_k + s_k w_k) w_k with w_k the velocity jump across that wave
   (w_l = U_l - U*, w_r = U* - U_r; a positive w is a shock, the linear U_s = c + s u_p
   Hugoniot; a negative w keeps the acoustic impedance). s = (gamma + 1)/2 makes the strong-shock
   pressure of a gamma-law gas exact. Newton on F(U*) = P*_left - P*_right (strictly decreasing)
   from the mean velocity; on return l->Z, r->Z are the secant impedances of the converged waves,
   so the acoustic formula below reproduces U* and P* exactly. Unlike an impedance built from
   the approach speed U_l - U_r alone, this answers a pressure jump (a hot gas against a cold
   one at rest, Sedov, LeBlanc) with a shock at once. */
static inline void CsphShockImpedance(CsphContactState *l, CsphContactState *r, PetscReal rhol, PetscReal rhor,
                                      PetscReal sl, PetscReal sr)
{
  const PetscReal Zl = l->Z, Zr = r->Z, al = rhol * sl, ar = rhor * sr;
  /* Newton from the acoustic U* (from the mean velocity when both Z are near zero, a cold gas,
     where the acoustic guess is useless). Where both of its waves are rarefactions (w <= 0) it is
     the root and the impedances stay acoustic: about half the pairs of a smooth flow end here. */
  PetscReal u = 0.5 * (l->U + r->U);
  if (Zl + Zr > CSPH_Z_TINY) {
    u = (l->U * Zl + r->U * Zr + l->P - r->P) / (Zl + Zr);
    if (l->U - u <= 0 && u - r->U <= 0) return;
  }
  /* the velocity scale includes the velocity a pressure difference drives ((P_l + P_r)/(Z_l + Z_r)
     ~ c): near rest a tolerance on |U| alone is never met (every pair of a gas at rest once took
     all 30 iterations). F is quadratic on each side of its kinks, so after a step below 1e-8 of the
     scale the next would be below 1e-16 of it: converged. */
  const PetscReal vs = PetscAbsReal(l->U) + PetscAbsReal(r->U) +
                       (PetscAbsReal(l->P) + PetscAbsReal(r->P)) / (Zl + Zr + al + ar + CSPH_Z_TINY);
  for (int it = 0; it < 30; it++) {
    const PetscReal wl = l->U - u, wr = u - r->U, pl = PetscMax(wl, 0), pr = PetscMax(wr, 0);
    const PetscReal F  = l->P + (Zl + al * pl) * wl - r->P - (Zr + ar * pr) * wr;
    const PetscReal dF = Zl + 2 * al * pl + Zr + 2 * ar * pr; /* -F'(u) */
    if (!(dF > CSPH_Z_TINY)) break;
    const PetscReal du = F / dF;
    if (!(PetscAbsReal(u + du) <= PETSC_MAX_REAL))
      break; /* inf or NaN (PetscIsInfOrNanReal: two calls into the library) */
    u += du;
    if (PetscAbsReal(du) <= 1e-8 * (vs + PetscAbsReal(u)) + 1e-300) break;
  }
  l->Z = Zl + al * PetscMax(l->U - u, 0);
  r->Z = Zr + ar * PetscMax(u - r->U, 0);
}

/* Contact velocity of the acoustic solution (docs/method.md sec. 4), the mean when both sides are
   cold. The pair passes also use it on other projections (the corrected strain, eq. 15). */
static inline PetscReal CsphContactVelocity(PetscReal Ul, PetscReal Zl, PetscReal Pl, PetscReal Ur, PetscReal Zr,
                                            PetscReal Pr)
{
  if (!(Zl + Zr > CSPH_Z_TINY)) return 0.5 * (Ul + Ur);
  const PetscReal iz = 1.0 / (Zl + Zr);
  return (Ul * Zl + Ur * Zr + (Pl - Pr)) * iz;
}

/* Acoustic solution (docs/method.md sec. 4):
   U* = (U_l Z_l + U_r Z_r + P_l - P_r)/(Z_l + Z_r),
   P* = (P_r Z_l + P_l Z_r - Z_l Z_r (U_r - U_l))/(Z_l + Z_r). */
static inline void CsphRiemannAcoustic(const CsphContactState *l, const CsphContactState *r, PetscReal *Pstar,
                                       PetscReal *Ustar)
{
  *Ustar = CsphContactVelocity(l->U, l->Z, l->P, r->U, r->Z, r->P);
  if (!(l->Z + r->Z > CSPH_Z_TINY)) { /* both sides cold (c = 0, e.g. Noh's initial state): no wave */
    *Pstar = 0.5 * (l->P + r->P);
    return;
  }
  const PetscReal iz = 1.0 / (l->Z + r->Z);
  *Pstar             = (r->P * l->Z + l->P * r->Z - l->Z * r->Z * (r->U - l->U)) * iz;
}

PETSC_EXTERN PetscFunctionList CsphRiemannList;
PETSC_EXTERN PetscErrorCode    CsphRiemannRegisterAll(void);
PETSC_EXTERN PetscErrorCode    CsphRiemannFromName(MPI_Comm comm, const char *name, CsphRiemann *rs);

#ifdef __cplusplus
}
#endif
#endif
