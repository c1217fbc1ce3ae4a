#include <csph/neighbours.h>
#include <stdlib.h>
#include "walk.h"

/* The cell coordinate of x along d: floor(x/size) - k0, a function of x alone, so a particle lies in
   the same cell on every rank, and in k0 .. k0 + nc - 1 for x in the span the list was built over (floor is
   monotone). (x - lo)/size with the rank's own corner lo = k0 size rounded differently for a
   particle on a cell face: Sod's lattice at eta = 1.35 has a column at 5 cells of 2.7 spacings, and
   its pairs were summed in an order that depended on the rank count.) */
static inline PetscInt CellCoord(const CsphCellList *cl, PetscReal x, int d)
{
  return (PetscInt)PetscFloorReal(x / cl->size) - cl->k0[d];
}

PetscErrorCode CsphCellListBuild(CsphCellList *cl, PetscInt n, const PetscReal *x, PetscInt stride, PetscReal size,
                                 const PetscInt64 *key)
{
  PetscReal  lo[CSPH_DIM], hi[CSPH_DIM];
  PetscInt   ncell = 1;
  PetscInt64 cells = 1;

  PetscFunctionBegin;
  for (int d = 0; d < CSPH_DIM; d++) {
    lo[d] = PETSC_MAX_REAL;
    hi[d] = PETSC_MIN_REAL;
  }
  for (PetscInt i = 0; i < n; i++) {
    for (int d = 0; d < CSPH_DIM; d++) {
      PetscReal v = x[i * stride + d];
      lo[d]       = PetscMin(lo[d], v);
      hi[d]       = PetscMax(hi[d], v);
    }
  }
  if (n == 0)
    for (int d = 0; d < CSPH_DIM; d++) lo[d] = hi[d] = 0;
  if (!(size > 0)) size = 1.0;
  cl->size = size;
  cl->nlev = 1;
  for (int d = 0; d < CSPH_DIM; d++) {
    const PetscReal nd = PetscFloorReal(hi[d] / size) - PetscFloorReal(lo[d] / size) + 1;
    /* particles spread over more than 1e8 kernel supports: no list of cells can hold that */
    PetscCheck(nd < 1e8 && cells * nd < 1e8, PETSC_COMM_SELF, PETSC_ERR_SUP,
               "cell list: the particles span %g kernel supports (%g); cap the smoothing length with -csph_h_max or "
               "check the scene",
               (double)nd, (double)size);
    cells *= (PetscInt64)nd;
    cl->k0[d] = (PetscInt)PetscFloorReal(lo[d] / size); /* anchored: the same cells on every rank */
    cl->nc[d] = (PetscInt)nd;
    ncell *= cl->nc[d];
  }
  if (ncell + 1 > cl->cap_cells) {
    PetscCall(PetscFree(cl->start));
    cl->cap_cells = 2 * (ncell + 1);
    PetscCall(PetscMalloc1(cl->cap_cells, &cl->start));
  }
  if (n > cl->cap_n) {
    PetscCall(PetscFree2(cl->order, cl->cell));
    cl->cap_n = n + n / 8 + 64;
    PetscCall(PetscMalloc2(cl->cap_n, &cl->order, cl->cap_n, &cl->cell));
  }
  /* counting sort by cell: stable, so equal inputs give equal orders */
  PetscCall(PetscArrayzero(cl->start, ncell + 1));
  for (PetscInt i = 0; i < n; i++) {
    PetscInt c = 0;
    for (int d = CSPH_DIM - 1; d >= 0; d--) {
      PetscInt k = CellCoord(cl, x[i * stride + d], d);
      c          = c * cl->nc[d] + PetscMin(k, cl->nc[d] - 1);
    }
    cl->cell[i] = c;
    cl->start[c + 1]++;
  }
  for (PetscInt c = 0; c < ncell; c++) cl->start[c + 1] += cl->start[c];
  for (PetscInt i = 0; i < n; i++) cl->order[cl->start[cl->cell[i]]++] = i;
  for (PetscInt c = ncell; c > 0; c--) cl->start[c] = cl->start[c - 1];
  cl->start[0] = 0;
  if (key) { /* insertion sort of each (small) cell by key */
    for (PetscInt c = 0; c < ncell; c++) {
      for (PetscInt i = cl->start[c] + 1; i < cl->start[c + 1]; i++) {
        PetscInt v = cl->order[i], j = i - 1;
        while (j >= cl->start[c] && key[cl->order[j]] > key[v]) {
          cl->order[j + 1] = cl->order[j];
          j--;
        }
        cl->order[j + 1] = v;
      }
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphCellListBuildLevels(CsphCellList *cl, PetscInt n, const PetscReal *x, const PetscReal *h,
                                       PetscInt stride, PetscReal support, PetscReal hmax, PetscInt nlev,
                                       const PetscInt64 *key)
{
  PetscInt cnt[CSPH_MAX_LEVELS + 1];

  PetscFunctionBegin;
  nlev = PetscMax(1, PetscMin(nlev, CSPH_MAX_LEVELS));
  if (!cl->lev) PetscCall(PetscCalloc1(CSPH_MAX_LEVELS, &cl->lev));
  if (n > cl->cap_n) {
    PetscCall(PetscFree2(cl->order, cl->cell));
    cl->cap_n = n + n / 8 + 64;
    PetscCall(PetscMalloc2(cl->cap_n, &cl->order, cl->cap_n, &cl->cell));
  }
  if (n > cl->cap_work) {
    PetscCall(PetscFree3(cl->wx, cl->wkey, cl->widx));
    cl->cap_work = n + n / 8 + 64;
    PetscCall(PetscMalloc3(CSPH_DIM * cl->cap_work, &cl->wx, cl->cap_work, &cl->wkey, cl->cap_work, &cl->widx));
  }
  PetscCall(PetscArrayzero(cnt, CSPH_MAX_LEVELS + 1));
  for (PetscInt i = 0; i < n; i++) { /* cl->cell holds the level of each record here */
    const PetscReal q = PetscLog2Real(hmax / h[i * stride]);
    cl->cell[i]       = q > 0 ? PetscMin(nlev - 1, (PetscInt)q) : 0;
    cnt[cl->cell[i] + 1]++;
  }
  cl->off[0] = 0;
  for (PetscInt l = 0; l < nlev; l++) cl->off[l + 1] = cl->off[l] + cnt[l + 1];
  for (PetscInt l = 0; l < nlev; l++) cnt[l] = cl->off[l];
  for (PetscInt i = 0; i < n; i++) cl->widx[cnt[cl->cell[i]]++] = i; /* records by level, in order */
  for (PetscInt l = 0; l < nlev; l++) {
    const PetscInt m = cl->off[l + 1] - cl->off[l], *idx = cl->widx + cl->off[l];
    cl->hlev[l] = hmax * PetscPowReal(2.0, -(PetscReal)l);
    for (PetscInt p = 0; p < m; p++) {
      for (int d = 0; d < CSPH_DIM; d++) cl->wx[CSPH_DIM * p + d] = x[idx[p] * stride + d];
      if (key) cl->wkey[p] = key[idx[p]];
    }
    PetscCall(CsphCellListBuild(&cl->lev[l], m, cl->wx, CSPH_DIM, support * cl->hlev[l], key ? cl->wkey : NULL));
    for (PetscInt p = 0; p < m; p++) cl->order[cl->off[l] + p] = idx[cl->lev[l].order[p]];
  }
  cl->nlev   = nlev;
  cl->size   = support * hmax;
  cl->nlarge = 0;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphCellListLarge(CsphCellList *cl, PetscInt n, const PetscReal *h, PetscInt stride, PetscReal hlarge)
{
  PetscFunctionBegin;
  cl->hlarge = hlarge;
  cl->nlarge = 0;
  for (PetscInt k = 0; k < n; k++)
    if (h[k * stride] > hlarge) {
      if (cl->nlarge == cl->cap_large) {
        PetscInt *l;
        cl->cap_large = 2 * cl->cap_large + 64;
        PetscCall(PetscMalloc1(cl->cap_large, &l));
        if (cl->nlarge) PetscCall(PetscArraycpy(l, cl->large, cl->nlarge));
        PetscCall(PetscFree(cl->large));
        cl->large = l;
      }
      cl->large[cl->nlarge++] = k;
    }
  PetscFunctionReturn(0);
}

/* The candidate walk over the cells: each pair (i, j) of records within the support once (half
   stencil: own cell, then the neighbour cells of larger index in the order below), pairs of two
   ghosts skipped. It reads only pt (x, h, ghost flag: DIM + 2 reals per record). */
typedef struct {
  PetscInt *pair, n, cap, failed;
} PairSink;

static inline void Keep(PairSink *s, PetscInt i, PetscInt j)
{
  if (s->n == s->cap) {
    PetscInt  cap = 2 * s->cap + 1024;
    PetscInt *p   = (PetscInt *)realloc(s->pair, sizeof(PetscInt) * 2 * (size_t)cap);
    if (!p) {
      s->failed = 1;
      return;
    }
    s->pair = p;
    s->cap  = cap;
  }
  s->pair[2 * s->n]     = i;
  s->pair[2 * s->n + 1] = j;
  s->n++;
}

#define PT_STRIDE (CSPH_DIM + 2)
static inline void Candidate(const PetscReal *pt, PetscInt i, PetscInt j, PairSink *s)
{
  const PetscReal *a = &pt[PT_STRIDE * i], *b = &pt[PT_STRIDE * j];
  PetscReal        dx[CSPH_DIM];
  for (int d = 0; d < CSPH_DIM; d++) dx[d] = a[d] - b[d];
  const PetscReal r2 = CsphDot(dx, dx), hab = 0.5 * (a[CSPH_DIM] + b[CSPH_DIM]);
  if (r2 >= 4.0 * hab * hab || r2 == 0.0) return;
  if (a[CSPH_DIM + 1] != 0.0 && b[CSPH_DIM + 1] != 0.0) return;
  Keep(s, i, j);
}

/* Pairs of records [i0, i1) x [j0, j1) (the same cell when self); with large, pairs that have a
   large record are left to the second phase of Walk. */
static inline void CellPairs(const PetscReal *pt, PetscInt i0, PetscInt i1, PetscInt j0, PetscInt j1, PetscBool self,
                             PairSink *s, PetscBool large, PetscReal hl)
{
  for (PetscInt i = i0; i < i1; i++) {
    if (large && pt[PT_STRIDE * i + CSPH_DIM] > hl) continue;
    for (PetscInt j = self ? i + 1 : j0; j < j1; j++) {
      if (large && pt[PT_STRIDE * j + CSPH_DIM] > hl) continue;
      Candidate(pt, i, j, s);
    }
  }
}

/* Half stencil: the neighbour cells after the own cell in the walk order (x fastest). */
#if CSPH_DIM == 2
#define NHALF 4
static const PetscInt HalfStencil[NHALF][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
#else
#define NHALF 13
static const PetscInt HalfStencil[NHALF][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0}, {-1, -1, 1},
                                               {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1}, {1, 0, 1},
                                               {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
#endif

/* The box of the records of each cell and their largest h (2 DIM + 1 reals per cell), for CellOutOfReach */
#define BOX_STRIDE (2 * CSPH_DIM + 1)
static PetscReal *CellBoxes(const CsphCellList *cl, PetscInt off, const PetscReal *pt, PetscInt ncell, PetscBool large)
{
  PetscReal *box = (PetscReal *)malloc(sizeof(PetscReal) * BOX_STRIDE * (size_t)PetscMax(ncell, 1));
  if (!box) return NULL;
  for (PetscInt c = 0; c < ncell; c++) {
    PetscReal *b = &box[BOX_STRIDE * c];
    for (int d = 0; d < CSPH_DIM; d++) b[d] = PETSC_MAX_REAL, b[CSPH_DIM + d] = -PETSC_MAX_REAL;
    b[2 * CSPH_DIM] = 0.0;
    for (PetscInt j = off + cl->start[c]; j < off + cl->start[c + 1]; j++) {
      const PetscReal *q = &pt[PT_STRIDE * j];
      if (large && q[CSPH_DIM] > cl->hlarge) continue;
      for (int d = 0; d < CSPH_DIM; d++) b[d] = PetscMin(b[d], q[d]), b[CSPH_DIM + d] = PetscMax(b[CSPH_DIM + d], q[d]);
      b[2 * CSPH_DIM] = PetscMax(b[2 * CSPH_DIM], q[CSPH_DIM]);
    }
  }
  return box;
}
/* Whether no record of the cell whose box is b can pair with record a: the distance from a to the box is at least
   h_a + the cell's largest h, so every candidate fails r2 < 4 hab^2 (the gap to the box is, in floating point too,
   no larger than |x_a - x_b| along each axis; the factor covers the rounding of 4 hab^2). Skipping such cells leaves
   the pair list, and its order, as it was (in 3-D about one candidate in seven is within reach, by the volumes of
   the 27 cells and the support; one in 50 on the dense side of a Sod strip, whose cells are sized for the light
   side's h). */
static inline PetscBool CellOutOfReach(const PetscReal *b, const PetscReal *a)
{
  PetscReal g2 = 0.0;
  for (int d = 0; d < CSPH_DIM; d++) {
    const PetscReal g = PetscMax(PetscMax(b[d] - a[d], a[d] - b[CSPH_DIM + d]), 0.0);
    g2 += g * g;
  }
  const PetscReal R = a[CSPH_DIM] + b[2 * CSPH_DIM];
  return (PetscBool)(g2 > R * R * (1.0 + 1e-10));
}

static void WalkGrid(const CsphCellList *cl, PetscInt off, const PetscReal *pt, PairSink *s, PetscBool large)
{
  PetscInt ncell = 1;
  for (int d = 0; d < CSPH_DIM; d++) ncell *= cl->nc[d];
  PetscReal *box = CellBoxes(cl, off, pt, ncell, large);
  if (!box) {
    s->failed = 1;
    return;
  }
  for (PetscInt c = 0; c < ncell; c++) {
    const PetscInt i0 = off + cl->start[c], i1 = off + cl->start[c + 1];
    if (i0 == i1) continue;
    PetscInt idx[CSPH_DIM], rem = c;
    for (int d = 0; d < CSPH_DIM; d++) {
      idx[d] = rem % cl->nc[d];
      rem /= cl->nc[d];
    }
    CellPairs(pt, i0, i1, 0, i1, PETSC_TRUE, s, large, cl->hlarge);
    for (int k = 0; k < NHALF; k++) {
      PetscInt cn = 0, ok = 1;
      for (int d = CSPH_DIM - 1; d >= 0 && ok; d--) {
        const PetscInt j = idx[d] + HalfStencil[k][d];
        ok               = j >= 0 && j < cl->nc[d];
        cn               = cn * cl->nc[d] + j;
      }
      if (!ok || cl->start[cn] == cl->start[cn + 1]) continue;
      for (PetscInt i = i0; i < i1; i++)
        if (!CellOutOfReach(&box[BOX_STRIDE * cn], &pt[PT_STRIDE * i]))
          CellPairs(pt, i, i + 1, off + cl->start[cn], off + cl->start[cn + 1], PETSC_FALSE, s, large, cl->hlarge);
    }
  }
  free(box);
}

/* Every pair once: the grid (cells of side support hlarge) for the pairs of two ordinary
   records, then each large record in sorted order with the ordinary ones within its own reach
   (cells in walk order) and with the large ones after it. The order in which a particle meets
   its pairs is then the same on every rank, as with the grid alone. */
/* Record i with the records of grid g (sorted positions off + its own) in the cells within R of it,
   in walk order; with hl > 0 only those of h <= hl. */
static void ReachPairs(const CsphCellList *g, PetscInt off, const PetscReal *pt, PetscInt i, PetscReal R, PetscReal hl,
                       PairSink *s)
{
  const PetscReal *a = &pt[PT_STRIDE * i];
  PetscInt         lo[CSPH_DIM], hi[CSPH_DIM], span = 1;
  for (int d = 0; d < CSPH_DIM; d++) {
    lo[d] = PetscMax(0, CellCoord(g, a[d] - R, d));
    hi[d] = PetscMin(g->nc[d] - 1, CellCoord(g, a[d] + R, d));
    span *= hi[d] >= lo[d] ? hi[d] - lo[d] + 1 : 0;
  }
  for (PetscInt sp = 0; sp < span; sp++) {
    PetscInt c = 0, rem = sp, idx[CSPH_DIM];
    for (int d = 0; d < CSPH_DIM; d++) {
      idx[d] = lo[d] + rem % (hi[d] - lo[d] + 1);
      rem /= hi[d] - lo[d] + 1;
    }
    for (int d = CSPH_DIM - 1; d >= 0; d--) c = c * g->nc[d] + idx[d];
    for (PetscInt j = off + g->start[c]; j < off + g->start[c + 1]; j++)
      if (hl <= 0 || pt[PT_STRIDE * j + CSPH_DIM] <= hl) Candidate(pt, i, j, s);
  }
}

/* Every pair once. Levels: per level (largest h first) its own pairs on its grid, then each of its
   records with the records of the finer levels within (h_i + their largest h), from their grids.
   One level: the grid (cells of side support hlarge) for the pairs of two ordinary records, then
   each large record in sorted order with the ordinary ones within its own reach (cells in walk
   order) and with the large ones after it. Either way the order in which a particle meets its
   pairs is the same on every rank. */
static void Walk(const CsphCellList *cl, const PetscReal *pt, PairSink *s)
{
  if (cl->nlev > 1) {
    for (PetscInt l = 0; l < cl->nlev; l++) {
      WalkGrid(&cl->lev[l], cl->off[l], pt, s, PETSC_FALSE);
      for (PetscInt i = cl->off[l]; i < cl->off[l + 1]; i++)
        for (PetscInt m = l + 1; m < cl->nlev; m++)
          if (cl->off[m + 1] > cl->off[m])
            ReachPairs(&cl->lev[m], cl->off[m], pt, i, pt[PT_STRIDE * i + CSPH_DIM] + cl->hlev[m], 0.0, s);
    }
    return;
  }
  if (!cl->nlarge) {
    WalkGrid(cl, 0, pt, s, PETSC_FALSE);
    return;
  }
  WalkGrid(cl, 0, pt, s, PETSC_TRUE);
  for (PetscInt q = 0; q < cl->nlarge; q++) {
    const PetscInt i = cl->large[q];
    /* the cells within 2 (h_a + hlarge)/2 of a */
    ReachPairs(cl, 0, pt, i, pt[PT_STRIDE * i + CSPH_DIM] + cl->hlarge, cl->hlarge, s);
    for (PetscInt q2 = q + 1; q2 < cl->nlarge; q2++) Candidate(pt, i, cl->large[q2], s);
  }
}

PetscErrorCode CsphCellListPairs(CsphCellList *cl, PetscInt n, const CsphPart *ps, PetscInt nown)
{
  PairSink s;

  PetscFunctionBegin;
  if (n > cl->cap_pt) {
    PetscCall(PetscFree(cl->pt));
    cl->cap_pt = n + n / 8 + 64;
    PetscCall(PetscMalloc1((size_t)PT_STRIDE * cl->cap_pt, &cl->pt));
  }
  for (PetscInt k = 0; k < n; k++) {
    PetscReal *q = &cl->pt[PT_STRIDE * k];
    for (int d = 0; d < CSPH_DIM; d++) q[d] = ps[k].x[d];
    q[CSPH_DIM]     = ps[k].h;
    q[CSPH_DIM + 1] = ps[k].src >= nown ? 1.0 : 0.0;
  }
  s.pair   = cl->pair; /* malloc'd by Keep (realloc), so freed with free() */
  s.n      = 0;
  s.cap    = cl->cap_pair;
  s.failed = 0;
  Walk(cl, cl->pt, &s);
  cl->pair     = s.pair;
  cl->cap_pair = s.cap;
  cl->npair    = s.n;
  PetscCheck(!s.failed, PETSC_COMM_SELF, PETSC_ERR_MEM, "pair list: out of memory at %" PetscInt_FMT " pairs", s.n);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphCellListDestroy(CsphCellList *cl)
{
  PetscFunctionBegin;
  free(cl->pair);
  cl->pair     = NULL;
  cl->cap_pair = cl->npair = 0;
  PetscCall(PetscFree(cl->pt));
  cl->cap_pt = 0;
  PetscCall(PetscFree(cl->large));
  cl->cap_large = cl->nlarge = 0;
  PetscCall(PetscFree(cl->start));
  PetscCall(PetscFree2(cl->order, cl->cell));
  cl->cap_cells = cl->cap_n = 0;
  for (PetscInt l = 0; cl->lev && l < CSPH_MAX_LEVELS; l++) PetscCall(CsphCellListDestroy(&cl->lev[l]));
  PetscCall(PetscFree(cl->lev));
  PetscCall(PetscFree3(cl->wx, cl->wkey, cl->widx));
  cl->cap_work = 0;
  PetscFunctionReturn(0);
}
