/* Deviatoric stress of a solid: the kinematics and the plastic return a strength model uses
   (issue 12, 14; derivation in docs/method-notes.md 10, 13). Storage is the symmetric upper
   triangle of dim.h (CSPH_NSYM components).
   2-D build: r-z (axisymmetric, no swirl) or x-y (plane strain); the state carries S_rr, S_rz,
   S_zz and the hoop (or out-of-plane) component is S_tt = -(S_rr + S_zz): the deviatoric rate
   keeps the trace zero, the r-z rotation only exchanges S_rr and S_zz through S_rz, and the
   radial return scales all components alike, so evolving S_tt would add a slot and nothing else.
   3-D build: all six components (xx, xy, xz, yy, yz, zz); the rate is traceless, so the trace
   stays zero to round-off and sqrt(3 J2) uses the six stored components. */
#ifndef CSPH_STRESS_H
#define CSPH_STRESS_H
#include <csph/dim.h>
#ifdef __cplusplus
extern "C" {
#endif

#if CSPH_DIM == 2
enum { CSPH_S_RR = 0, CSPH_S_RZ = 1, CSPH_S_ZZ = 2 };
#endif

/* Jaumann rate (docs/materials.md) dS/dt = 2G (D - tr(D)/3 I) + W S - S W from the velocity
   gradient g[i DIM + j] = dU_i/dx_j, with D and W its symmetric and antisymmetric parts.
   hoop = U^r/r in r-z (the hoop strain rate, part of tr D), 0 in plane strain and in 3-D.
   2-D: the only spin component is w = W_rz; written out,
   dS_rr = 2G (D_rr - tr/3) + 2 w S_rz, dS_zz = 2G (D_zz - tr/3) - 2 w S_rz,
   dS_rz = 2G D_rz + w (S_zz - S_rr); the hoop rate is 2G (hoop - tr/3), minus the sum of the two.
   3-D: (W S - S W)_ij = sum_k W_ik S_kj - S_ik W_kj over the full tensors. */
static inline void CsphStressRate(PetscReal G, const PetscReal S[CSPH_NSYM], const PetscReal g[CSPH_DIM * CSPH_DIM],
                                  PetscReal hoop, PetscReal dS[CSPH_NSYM])
{
#if CSPH_DIM == 2
  const PetscReal tr3 = (g[0] + g[3] + hoop) / 3.0, Drz = 0.5 * (g[1] + g[2]), w = 0.5 * (g[1] - g[2]);
  dS[CSPH_S_RR] = 2.0 * G * (g[0] - tr3) + 2.0 * w * S[CSPH_S_RZ];
  dS[CSPH_S_ZZ] = 2.0 * G * (g[3] - tr3) - 2.0 * w * S[CSPH_S_RZ];
  dS[CSPH_S_RZ] = 2.0 * G * Drz + w * (S[CSPH_S_ZZ] - S[CSPH_S_RR]);
#else
  PetscReal       T[3][3], W[3][3];
  const PetscReal tr3 = (g[0] + g[4] + g[8] + hoop) / 3.0;
  for (int k = 0; k < CSPH_NSYM; k++) T[CsphSymRow(k)][CsphSymCol(k)] = T[CsphSymCol(k)][CsphSymRow(k)] = S[k];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) W[i][j] = 0.5 * (g[3 * i + j] - g[3 * j + i]);
  for (int k = 0; k < CSPH_NSYM; k++) {
    const int i = CsphSymRow(k), j = CsphSymCol(k);
    PetscReal rot = 0.0;
    for (int q = 0; q < 3; q++) rot += W[i][q] * T[q][j] - T[i][q] * W[q][j];
    dS[k] = 2.0 * G * (0.5 * (g[3 * i + j] + g[3 * j + i]) - (i == j ? tr3 : 0.0)) + rot;
  }
#endif
}

/* von Mises equivalent stress sqrt(3 J2), J2 = S:S/2 (2-D: with S_tt = -(S_rr + S_zz)) */
static inline PetscReal CsphVonMises(const PetscReal S[CSPH_NSYM])
{
#if CSPH_DIM == 2
  const PetscReal tt = -(S[CSPH_S_RR] + S[CSPH_S_ZZ]);
  const PetscReal J2 = 0.5 * (S[CSPH_S_RR] * S[CSPH_S_RR] + S[CSPH_S_ZZ] * S[CSPH_S_ZZ] + tt * tt) +
                       S[CSPH_S_RZ] * S[CSPH_S_RZ];
#else
  PetscReal J2 = 0.0;
  for (int k = 0; k < CSPH_NSYM; k++) J2 += (CsphSymRow(k) == CsphSymCol(k) ? 0.5 : 1.0) * S[k] * S[k];
#endif
  return PetscSqrtReal(3.0 * J2);
}

/* Radial return onto the von Mises surface of yield stress Y (elastic-perfectly plastic, Wilkins
   1964): S scaled by Y/sigma_eq where sigma_eq > Y. Returns the equivalent plastic strain
   increment (sigma_eq - Y)/(3G) (0 for an elastic state). */
static inline PetscReal CsphRadialReturn(PetscReal G, PetscReal Y, PetscReal S[CSPH_NSYM])
{
  const PetscReal seq = CsphVonMises(S);
  if (!(seq > Y)) return 0.0;
  const PetscReal f = Y / seq;
  for (int k = 0; k < CSPH_NSYM; k++) S[k] *= f;
  return (seq - Y) / (3.0 * G);
}

#ifdef __cplusplus
}
#endif
#endif
