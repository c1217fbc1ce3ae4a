/* Private: the cell walk shared by every pair pass. Visits each pair (i, j) of the cell-sorted
   records within the kernel support once (half stencil: own cell, east, north-west, north,
   north-east), skipping pairs of two ghosts, and calls fn with dx = x_i - x_j. fn is a
   compile-time constant at every call site, so the compiler inlines it. */
#ifndef CSPH_NEIGHBOURS_WALK_H
#define CSPH_NEIGHBOURS_WALK_H
#include <csph/neighbours.h>
#include <csph/particles.h>

typedef void (*CsphPairFn)(PetscInt i, PetscInt j, PetscReal dx, PetscReal dy, PetscReal r2, PetscReal hab, void *ctx);

static inline void CsphCellPairs(const CsphPart *ps, PetscInt i0, PetscInt i1, PetscInt j0, PetscInt j1, PetscBool self, PetscInt nown, CsphPairFn fn, void *ctx)
{
  for (PetscInt i = i0; i < i1; i++) {
    const CsphPart *a      = &ps[i];
    const PetscBool aghost = a->src >= nown;
    for (PetscInt j = self ? i + 1 : j0; j < j1; j++) {
      const CsphPart *b  = &ps[j];
      const PetscReal dx = a->x[0] - b->x[0], dy = a->x[1] - b->x[1];
      const PetscReal r2 = dx * dx + dy * dy, hab = 0.5 * (a->h + b->h);
      if (r2 >= 4.0 * hab * hab || r2 == 0.0) continue;
      if (aghost && b->src >= nown) continue;
      fn(i, j, dx, dy, r2, hab, ctx);
    }
  }
}

static inline void CsphCellWalk(const CsphCellList *cl, const CsphPart *ps, PetscInt nown, CsphPairFn fn, void *ctx)
{
  static const PetscInt off[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  const PetscInt        nx = cl->nc[0], ny = cl->nc[1];
  for (PetscInt cy = 0; cy < ny; cy++) {
    for (PetscInt cx = 0; cx < nx; cx++) {
      const PetscInt c = cy * nx + cx, i0 = cl->start[c], i1 = cl->start[c + 1];
      if (i0 == i1) continue;
      CsphCellPairs(ps, i0, i1, 0, i1, PETSC_TRUE, nown, fn, ctx);
      for (int k = 0; k < 4; k++) {
        const PetscInt jx = cx + off[k][0], jy = cy + off[k][1];
        if (jx < 0 || jx >= nx || jy >= ny) continue;
        const PetscInt cn = jy * nx + jx;
        CsphCellPairs(ps, i0, i1, cl->start[cn], cl->start[cn + 1], PETSC_FALSE, nown, fn, ctx);
      }
    }
  }
}
#endif
