/* Private: the cell walk shared by every pair pass. Visits each pair (i, j) of the cell-sorted
   records within the kernel support once (half stencil: own cell, then the neighbour cells of
   larger index in the order below), skipping pairs of two ghosts, and calls fn with
   dx = x_i - x_j. fn is a compile-time constant at every call site, so the compiler inlines it. */
#ifndef CSPH_NEIGHBOURS_WALK_H
#define CSPH_NEIGHBOURS_WALK_H
#include <csph/neighbours.h>
#include <csph/particles.h>

typedef void (*CsphPairFn)(PetscInt i, PetscInt j, const PetscReal dx[CSPH_DIM], PetscReal r2, PetscReal hab,
                           void *ctx);

/* Pairs of records [i0, i1) x [j0, j1) (the same cell when self); with large, pairs that have a
   large record are left to the second phase of CsphCellWalk. large is a compile-time constant at
   the call sites, so the common case carries no test. */
static inline void CsphCellPairs(const CsphPart *ps, PetscInt i0, PetscInt i1, PetscInt j0, PetscInt j1, PetscBool self,
                                 PetscInt nown, CsphPairFn fn, void *ctx, PetscBool large, PetscReal hl)
{
  for (PetscInt i = i0; i < i1; i++) {
    const CsphPart *a      = &ps[i];
    const PetscBool aghost = a->src >= nown;
    if (large && a->h > hl) continue;
    for (PetscInt j = self ? i + 1 : j0; j < j1; j++) {
      const CsphPart *b = &ps[j];
      PetscReal       dx[CSPH_DIM];
      if (large && b->h > hl) continue;
      for (int d = 0; d < CSPH_DIM; d++) dx[d] = a->x[d] - b->x[d];
      const PetscReal r2 = CsphDot(dx, dx), hab = 0.5 * (a->h + b->h);
      if (r2 >= 4.0 * hab * hab || r2 == 0.0) continue;
      if (aghost && b->src >= nown) continue;
      fn(i, j, dx, r2, hab, ctx);
    }
  }
}

/* Half stencil: the neighbour cells after the own cell in the walk order (x fastest). */
#if CSPH_DIM == 2
#define CSPH_NHALF 4
static const PetscInt CsphHalfStencil[CSPH_NHALF][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
#else
#define CSPH_NHALF 13
static const PetscInt CsphHalfStencil[CSPH_NHALF][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0}, {-1, -1, 1},
                                                        {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1}, {1, 0, 1},
                                                        {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
#endif

static inline void CsphCellWalkGrid(const CsphCellList *cl, const CsphPart *ps, PetscInt nown, CsphPairFn fn, void *ctx,
                                    PetscBool large)
{
  PetscInt ncell = 1;
  for (int d = 0; d < CSPH_DIM; d++) ncell *= cl->nc[d];
  for (PetscInt c = 0; c < ncell; c++) {
    const PetscInt i0 = cl->start[c], i1 = cl->start[c + 1];
    if (i0 == i1) continue;
    PetscInt idx[CSPH_DIM], rem = c;
    for (int d = 0; d < CSPH_DIM; d++) {
      idx[d] = rem % cl->nc[d];
      rem /= cl->nc[d];
    }
    CsphCellPairs(ps, i0, i1, 0, i1, PETSC_TRUE, nown, fn, ctx, large, cl->hlarge);
    for (int k = 0; k < CSPH_NHALF; k++) {
      PetscInt cn = 0, ok = 1;
      for (int d = CSPH_DIM - 1; d >= 0 && ok; d--) {
        const PetscInt j = idx[d] + CsphHalfStencil[k][d];
        ok               = j >= 0 && j < cl->nc[d];
        cn               = cn * cl->nc[d] + j;
      }
      if (ok)
        CsphCellPairs(ps, i0, i1, cl->start[cn], cl->start[cn + 1], PETSC_FALSE, nown, fn, ctx, large, cl->hlarge);
    }
  }
}

/* One pair (i, j) of a large record i, if within the support */
static inline void CsphLargePair(const CsphPart *ps, PetscInt i, PetscInt j, PetscInt nown, CsphPairFn fn, void *ctx)
{
  const CsphPart *a = &ps[i], *b = &ps[j];
  PetscReal       dx[CSPH_DIM];
  for (int d = 0; d < CSPH_DIM; d++) dx[d] = a->x[d] - b->x[d];
  const PetscReal r2 = CsphDot(dx, dx), hab = 0.5 * (a->h + b->h);
  if (r2 >= 4.0 * hab * hab || r2 == 0.0) return;
  if (a->src >= nown && b->src >= nown) return;
  fn(i, j, dx, r2, hab, ctx);
}

/* Every pair once: the grid (cells of side support hlarge) for the pairs of two ordinary
   records, then each large record in sorted order with the ordinary ones within its own reach
   (cells in walk order) and with the large ones after it. The order in which a particle meets
   its pairs is then the same on every rank, as with the grid alone. */
static inline void CsphCellWalk(const CsphCellList *cl, const CsphPart *ps, PetscInt nown, CsphPairFn fn, void *ctx)
{
  if (!cl->nlarge) {
    CsphCellWalkGrid(cl, ps, nown, fn, ctx, PETSC_FALSE);
    return;
  }
  CsphCellWalkGrid(cl, ps, nown, fn, ctx, PETSC_TRUE);
  for (PetscInt q = 0; q < cl->nlarge; q++) {
    const PetscInt  i = cl->large[q];
    const CsphPart *a = &ps[i];
    PetscInt        lo[CSPH_DIM], hi[CSPH_DIM], span = 1;
    for (int d = 0; d < CSPH_DIM; d++) { /* the cells within 2 (h_a + hlarge)/2 of a */
      const PetscReal R = a->h + cl->hlarge;
      lo[d]             = PetscMax(0, (PetscInt)PetscFloorReal((a->x[d] - R - cl->lo[d]) / cl->size));
      hi[d]             = PetscMin(cl->nc[d] - 1, (PetscInt)PetscFloorReal((a->x[d] + R - cl->lo[d]) / cl->size));
      span *= hi[d] >= lo[d] ? hi[d] - lo[d] + 1 : 0;
    }
    for (PetscInt s = 0; s < span; s++) {
      PetscInt c = 0, rem = s, idx[CSPH_DIM];
      for (int d = 0; d < CSPH_DIM; d++) {
        idx[d] = lo[d] + rem % (hi[d] - lo[d] + 1);
        rem /= hi[d] - lo[d] + 1;
      }
      for (int d = CSPH_DIM - 1; d >= 0; d--) c = c * cl->nc[d] + idx[d];
      for (PetscInt j = cl->start[c]; j < cl->start[c + 1]; j++)
        if (ps[j].h <= cl->hlarge) CsphLargePair(ps, i, j, nown, fn, ctx);
    }
    for (PetscInt q2 = q + 1; q2 < cl->nlarge; q2++) CsphLargePair(ps, i, cl->large[q2], nown, fn, ctx);
  }
}
#endif
