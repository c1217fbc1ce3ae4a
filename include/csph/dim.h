/* The spatial dimension, fixed per build (CMake option CSPH_DIM, default 2: the planar x-y or
   the r-z half-plane). Every pass over particles loops to CSPH_DIM, so a 2-D build pays nothing
   for the third coordinate and a 3-D build compiles from the same sources. */
#ifndef CSPH_DIM_H
#define CSPH_DIM_H
#include <petscsys.h>

#ifndef CSPH_DIM
#define CSPH_DIM 2
#endif
#if CSPH_DIM != 2 && CSPH_DIM != 3
#error "CSPH_DIM must be 2 or 3"
#endif

/* Components of a symmetric DIM x DIM tensor, stored as the upper triangle row by row:
   2-D (xx, xy, yy), 3-D (xx, xy, xz, yy, yz, zz). */
#define CSPH_NSYM (CSPH_DIM * (CSPH_DIM + 1) / 2)

/* Row and column of symmetric component k. */
static inline int CsphSymRow(int k)
{
#if CSPH_DIM == 2
  return k == 2;
#else
  return k < 3 ? 0 : (k < 5 ? 1 : 2);
#endif
}
static inline int CsphSymCol(int k)
{
#if CSPH_DIM == 2
  return k > 0;
#else
  static const int col[6] = {0, 1, 2, 1, 2, 2};
  return col[k];
#endif
}

/* a . b, summed in coordinate order (the order fixes the round-off) */
static inline PetscReal CsphDot(const PetscReal a[CSPH_DIM], const PetscReal b[CSPH_DIM])
{
  PetscReal s = a[0] * b[0];
  for (int d = 1; d < CSPH_DIM; d++) s += a[d] * b[d];
  return s;
}

/* det M of a symmetric M in upper-triangle storage */
static inline PetscReal CsphSymDet(const PetscReal M[CSPH_NSYM])
{
#if CSPH_DIM == 2
  return M[0] * M[2] - M[1] * M[1];
#else
  return M[0] * (M[3] * M[5] - M[4] * M[4]) - M[1] * (M[1] * M[5] - M[4] * M[2]) + M[2] * (M[1] * M[4] - M[3] * M[2]);
#endif
}
/* y = M x for a symmetric M in upper-triangle storage */
static inline void CsphSymMult(const PetscReal M[CSPH_NSYM], const PetscReal x[CSPH_DIM], PetscReal y[CSPH_DIM])
{
#if CSPH_DIM == 2
  y[0] = M[0] * x[0] + M[1] * x[1];
  y[1] = M[1] * x[0] + M[2] * x[1];
#else
  y[0] = M[0] * x[0] + M[1] * x[1] + M[2] * x[2];
  y[1] = M[1] * x[0] + M[3] * x[1] + M[4] * x[2];
  y[2] = M[2] * x[0] + M[4] * x[1] + M[5] * x[2];
#endif
}

/* h^(DIM + 1): the kernel gradient W'/h carries sigma / h^DIM / h */
static inline PetscReal CsphHPowGrad(PetscReal h)
{
#if CSPH_DIM == 2
  return h * h * h;
#else
  return h * h * h * h;
#endif
}

#endif
