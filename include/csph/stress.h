/* Deviatoric stress of a solid in r-z (axisymmetric, no swirl) or x-y (plane strain): the
   kinematics and the plastic return a strength model uses (issue 12; derivation in
   docs/method-notes.md 10). The state carries S_rr, S_rz, S_zz; the hoop (or out-of-plane)
   component is S_tt = -(S_rr + S_zz): the deviatoric rate keeps the trace zero, the r-z rotation
   only exchanges S_rr and S_zz through S_rz, and the radial return scales all components alike,
   so evolving S_tt would add a slot and nothing else. */
#ifndef CSPH_STRESS_H
#define CSPH_STRESS_H
#include <petscsys.h>
#ifdef __cplusplus
extern "C" {
#endif

enum { CSPH_S_RR = 0, CSPH_S_RZ = 1, CSPH_S_ZZ = 2, CSPH_NSTRESS_RZ = 3 };

/* Velocity gradient of a particle: g[0] = dU^r/dr, g[1] = dU^r/dz, g[2] = dU^z/dr, g[3] = dU^z/dz;
   hoop = U^r/r in r-z (the hoop strain rate), 0 in plane strain.
   Jaumann rate (docs/materials.md): dS/dt = 2G (D - tr(D)/3 I) + W S - S W, W the spin
   W_ij = (dU_i/dx_j - dU_j/dx_i)/2, whose only component in r-z is w = W_rz; written out,
   dS_rr = 2G (D_rr - tr/3) + 2 w S_rz, dS_zz = 2G (D_zz - tr/3) - 2 w S_rz,
   dS_rz = 2G D_rz + w (S_zz - S_rr); the hoop rate is 2G (hoop - tr/3), minus the sum of the two. */
static inline void CsphStressRate(PetscReal G, const PetscReal S[CSPH_NSTRESS_RZ], const PetscReal g[4], PetscReal hoop,
                                  PetscReal dS[CSPH_NSTRESS_RZ])
{
  const PetscReal tr3 = (g[0] + g[3] + hoop) / 3.0, Drz = 0.5 * (g[1] + g[2]), w = 0.5 * (g[1] - g[2]);
  dS[CSPH_S_RR] = 2.0 * G * (g[0] - tr3) + 2.0 * w * S[CSPH_S_RZ];
  dS[CSPH_S_ZZ] = 2.0 * G * (g[3] - tr3) - 2.0 * w * S[CSPH_S_RZ];
  dS[CSPH_S_RZ] = 2.0 * G * Drz + w * (S[CSPH_S_ZZ] - S[CSPH_S_RR]);
}

/* von Mises equivalent stress sqrt(3 J2), J2 = (S_rr^2 + S_zz^2 + S_tt^2)/2 + S_rz^2 */
static inline PetscReal CsphVonMises(const PetscReal S[CSPH_NSTRESS_RZ])
{
  const PetscReal tt = -(S[CSPH_S_RR] + S[CSPH_S_ZZ]);
  const PetscReal J2 = 0.5 * (S[CSPH_S_RR] * S[CSPH_S_RR] + S[CSPH_S_ZZ] * S[CSPH_S_ZZ] + tt * tt) +
                       S[CSPH_S_RZ] * S[CSPH_S_RZ];
  return PetscSqrtReal(3.0 * J2);
}

/* Radial return onto the von Mises surface of yield stress Y (elastic-perfectly plastic, Wilkins
   1964): S scaled by Y/sigma_eq where sigma_eq > Y. Returns the equivalent plastic strain
   increment (sigma_eq - Y)/(3G) (0 for an elastic state). */
static inline PetscReal CsphRadialReturn(PetscReal G, PetscReal Y, PetscReal S[CSPH_NSTRESS_RZ])
{
  const PetscReal seq = CsphVonMises(S);
  if (!(seq > Y)) return 0.0;
  const PetscReal f = Y / seq;
  for (int k = 0; k < CSPH_NSTRESS_RZ; k++) S[k] *= f;
  return (seq - Y) / (3.0 * G);
}

#ifdef __cplusplus
}
#endif
#endif
