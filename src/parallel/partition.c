/* Coarse-cell decomposition: grid, owners (slab or METIS), migration (include/csph/halo.h). */
#include <csph/halo.h>
#include <csph/options.h>
#include <metis.h>

const char *CsphBalanceNames[] = {"none", "slab", "metis", NULL};

PetscErrorCode CsphPartitionSetFromOptions(MPI_Comm comm, CsphPartition *p)
{
  PetscInt bal = CSPH_BALANCE_METIS;

  PetscFunctionBegin;
  p->comm = comm;
  PetscCallMPI(MPI_Comm_rank(comm, &p->rank));
  PetscCallMPI(MPI_Comm_size(comm, &p->nranks));
  PetscOptionsBegin(comm, NULL, "csph decomposition", "csph");
  PetscCall(CsphOptionsChoice("-csph_balance_type", "Load balancing of the coarse-cell decomposition", CsphBalanceNames,
                              &bal, NULL));
  p->balance = (CsphBalanceType)bal;
  PetscCall(CsphOptionsReal("-csph_balance_threshold", "Repartition when max/mean particles per rank exceeds this", 1.1,
                            &p->balance_threshold, CSPH_RANGE(1.0, PETSC_MAX_REAL, PETSC_FALSE, PETSC_FALSE), NULL));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

PetscErrorCode CsphPartitionDestroy(CsphPartition *p)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(p->owner));
  p->ncap = 0;
  PetscFunctionReturn(0);
}

/* Reach of the halo: the farthest two particles of h_max can be and still interact in a step */
static PetscReal HaloReach(const CsphPartition *p, PetscReal hmax)
{
  return 2.0 * CsphHaloAllow(p, hmax);
}

static inline PetscInt CoarseIndex(const CsphPartition *p, PetscInt d, PetscReal x)
{
  PetscInt i = (PetscInt)PetscFloorReal((x - p->lo[d]) / p->csize[d]);
  return PetscMin(PetscMax(i, 0), p->nc[d] - 1);
}

/* Coarse cell of a position (x fastest) */
static inline PetscInt CoarseCell(const CsphPartition *p, const PetscReal *x)
{
  PetscInt c = 0;
  for (int d = CSPH_DIM - 1; d >= 0; d--) c = c * p->nc[d] + CoarseIndex(p, d, x[d]);
  return c;
}

static inline PetscInt NCells(const CsphPartition *p)
{
  PetscInt n = 1;
  for (int d = 0; d < CSPH_DIM; d++) n *= p->nc[d];
  return n;
}

/* Global bounding box: b[2d] = -lo_d, b[2d + 1] = hi_d */
static PetscErrorCode Extent(const CsphPartition *p, const CsphStateLayout *L, const PetscReal *st, PetscInt n,
                             PetscReal b[2 * CSPH_DIM])
{
  PetscFunctionBegin;
  for (int k = 0; k < 2 * CSPH_DIM; k++) b[k] = PETSC_MIN_REAL;
  for (PetscInt i = 0; i < n; i++)
    for (int d = 0; d < CSPH_DIM; d++) {
      const PetscReal x = st[i * L->bs + L->x + d];
      b[2 * d]          = PetscMax(b[2 * d], -x);
      b[2 * d + 1]      = PetscMax(b[2 * d + 1], x);
    }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, b, 2 * CSPH_DIM, MPIU_REAL, MPIU_MAX, p->comm));
  PetscFunctionReturn(0);
}

/* The coarse grid is kept from step to step (so is the partition) while its cells stay wider
   than the halo reach and the particles stay inside it; otherwise it is rebuilt with 20 %
   headroom in the cell size and two spare cells on every open side. */
static PetscErrorCode CoarseGrid(CsphPartition *p, const CsphDomain *dom, const PetscReal b[2 * CSPH_DIM],
                                 PetscReal hmax, PetscBool *rebuilt)
{
  PetscBool ok = p->grid_valid;

  PetscFunctionBegin;
  p->reach = HaloReach(p, hmax);
  for (int d = 0; d < CSPH_DIM && ok; d++) {
    if (p->csize[d] < p->reach && !(CsphDomainPeriodic(dom, d) && p->nc[d] == 1)) ok = PETSC_FALSE;
    if (!CsphDomainPeriodic(dom, d) && (-b[2 * d] < p->lo[d] || b[2 * d + 1] >= p->lo[d] + p->nc[d] * p->csize[d]))
      ok = PETSC_FALSE;
  }
  *rebuilt = !ok;
  if (ok) PetscFunctionReturn(0);
  for (int d = 0; d < CSPH_DIM; d++) {
    const PetscReal size = 1.2 * p->reach;
    if (CsphDomainPeriodic(dom, d)) {
      /* a period thinner than a cell is one cell; the halo then sends as many images (+-L,
         +-2L, ...) as the kernel support with the margin for h growth needs */
      const PetscReal L = dom->hi[d] - dom->lo[d];
      p->lo[d]          = dom->lo[d];
      p->nc[d]          = PetscMax(1, (PetscInt)(L / size));
      p->csize[d]       = L / p->nc[d];
    } else {
      p->csize[d]        = size;
      p->lo[d]           = -b[2 * d] - 2 * size;
      const PetscReal nd = PetscFloorReal((b[2 * d + 1] - p->lo[d]) / size) + 3;
      /* particles spread over more than 1e8 halo reaches: no grid of coarse cells can hold that */
      PetscCheck(nd < 1e8, p->comm, PETSC_ERR_SUP,
                 "decomposition: the particles span %g halo reaches of %g; cap the smoothing length with -csph_h_max "
                 "or check the scene",
                 (double)nd, (double)size);
      p->nc[d] = (PetscInt)nd;
    }
  }
  {
    PetscReal cells = 1;
    for (int d = 0; d < CSPH_DIM; d++) cells *= p->nc[d];
    PetscCheck(cells < 1e8, p->comm, PETSC_ERR_SUP,
               "decomposition: %g coarse cells; cap the smoothing length with -csph_h_max or check the scene",
               (double)cells);
  }
  if (NCells(p) > p->ncap) {
    PetscCall(PetscFree(p->owner));
    p->ncap = NCells(p);
    PetscCall(PetscMalloc1(p->ncap, &p->owner));
  }
  p->grid_valid = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/* Index of cell c along coordinate d (x fastest) */
static inline PetscInt CellIndex(const CsphPartition *p, PetscInt c, int d)
{
  for (int k = 0; k < d; k++) c /= p->nc[k];
  return c % p->nc[d];
}

/* Cell at offset o (in -1..1 per coordinate) from c, wrapped across periodic sides; -1 outside */
static PetscInt Neighbour(const CsphPartition *p, const CsphDomain *dom, PetscInt c, const PetscInt o[CSPH_DIM])
{
  PetscInt cn = 0;
  for (int d = CSPH_DIM - 1; d >= 0; d--) {
    PetscInt j = CellIndex(p, c, d) + o[d];
    if (j < 0 || j >= p->nc[d]) {
      if (!CsphDomainPeriodic(dom, d)) return -1;
      j = (j + p->nc[d]) % p->nc[d];
    }
    cn = cn * p->nc[d] + j;
  }
  return cn;
}

/* Offsets of the 3^DIM block around a cell, the centre included */
#define NBLOCK (CSPH_DIM == 2 ? 9 : 27)
static void BlockOffset(PetscInt k, PetscInt o[CSPH_DIM])
{
  for (int d = 0; d < CSPH_DIM; d++) {
    o[d] = k % 3 - 1;
    k /= 3;
  }
}

/* Slab owners: contiguous runs of equal particle count along the longest direction
   (none: equal lengths instead, the unbalanced geometric split used for comparison). */
static void SlabOwners(CsphPartition *p, const PetscInt *cnt, PetscBool bycount)
{
  PetscInt ncell = NCells(p), major = 0;
  double   total = 0, cum = 0;

  for (int d = 1; d < CSPH_DIM; d++)
    if (p->nc[d] > p->nc[major]) major = d;
  for (PetscInt c = 0; c < ncell; c++) total += bycount ? cnt[c] : 1;
  /* cells in order of the major index, the others after it */
  for (PetscInt a = 0; a < p->nc[major]; a++)
    for (PetscInt c = 0; c < ncell; c++) {
      if (CellIndex(p, c, major) != a) continue;
      const double wgt = bycount ? cnt[c] : 1;
      PetscInt     r   = total > 0 ? (PetscInt)((cum + 0.5 * wgt) * p->nranks / total) : 0;
      p->owner[c]      = PetscMin(r, p->nranks - 1);
      cum += wgt;
    }
}

/* METIS k-way partition of the graph of non-empty coarse cells (3^DIM - 1 neighbour adjacency,
   periodic wrap), vertex weight = particle count. Computed on rank 0 with a fixed seed and
   broadcast, so every rank (and every rerun) gets the same owners. Empty cells take the owner
   of a neighbour, so particles moving into them have a home. */
static PetscErrorCode MetisOwners(CsphPartition *p, const CsphDomain *dom, const PetscInt *cnt)
{
  PetscInt ncell = NCells(p);

  PetscFunctionBegin;
  if (p->rank == 0) {
    idx_t    *vid, *xadj, *adj, *vw, *part, nv = 0, ne = 0, ncon = 1, np = p->nranks, obj, opt[METIS_NOPTIONS];
    PetscInt *prev, o[CSPH_DIM];
    PetscCall(PetscMalloc1(ncell, &vid));
    for (PetscInt c = 0; c < ncell; c++) vid[c] = cnt[c] > 0 ? nv++ : -1;
    PetscCall(PetscMalloc5(nv + 1, &xadj, (NBLOCK - 1) * nv + 1, &adj, nv + 1, &vw, nv + 1, &part, ncell, &prev));
    xadj[0] = 0;
    for (PetscInt c = 0; c < ncell; c++) {
      if (vid[c] < 0) continue;
      for (PetscInt k = 0; k < NBLOCK; k++) {
        BlockOffset(k, o);
        const PetscInt cn  = Neighbour(p, dom, c, o);
        PetscInt       dup = 0;
        if (cn < 0 || cn == c || vid[cn] < 0) continue;
        for (idx_t q = xadj[vid[c]]; q < ne; q++) dup |= adj[q] == vid[cn];
        if (!dup) adj[ne++] = vid[cn];
      }
      vw[vid[c]]       = (idx_t)cnt[c];
      xadj[vid[c] + 1] = ne;
    }
    METIS_SetDefaultOptions(opt);
    opt[METIS_OPTION_SEED] = 7;
    if (np > 1 && nv > np) {
      int err = METIS_PartGraphKway(&nv, &ncon, xadj, adj, vw, NULL, NULL, &np, NULL, NULL, opt, &obj, part);
      PetscCheck(err == METIS_OK, PETSC_COMM_SELF, PETSC_ERR_LIB, "METIS_PartGraphKway failed (%d)", err);
    } else {
      for (idx_t v = 0; v < nv; v++) part[v] = (idx_t)((v * (PetscInt64)np) / PetscMax(nv, 1));
    }
    for (PetscInt c = 0; c < ncell; c++) p->owner[c] = vid[c] >= 0 ? (PetscInt)part[vid[c]] : -1;
    /* empty cells: owner of a neighbour, one ring per sweep (deterministic) */
    for (PetscBool changed = PETSC_TRUE; changed && nv > 0;) {
      changed = PETSC_FALSE;
      PetscCall(PetscArraycpy(prev, p->owner, ncell));
      for (PetscInt c = 0; c < ncell; c++) {
        if (prev[c] >= 0) continue;
        for (PetscInt k = 0; k < NBLOCK && p->owner[c] < 0; k++) {
          BlockOffset(k, o);
          PetscInt cn = 0, inside = 1;
          for (int d = CSPH_DIM - 1; d >= 0; d--) {
            const PetscInt j = CellIndex(p, c, d) + o[d];
            inside           = inside && j >= 0 && j < p->nc[d];
            cn               = cn * p->nc[d] + j;
          }
          if (inside && prev[cn] >= 0) p->owner[c] = prev[cn];
        }
        changed = (PetscBool)(changed || p->owner[c] >= 0);
      }
    }
    for (PetscInt c = 0; c < ncell; c++)
      if (p->owner[c] < 0) p->owner[c] = 0;
    PetscCall(PetscFree5(xadj, adj, vw, part, prev));
    PetscCall(PetscFree(vid));
  }
  PetscCallMPI(MPI_Bcast(p->owner, (PetscMPIInt)ncell, MPIU_INT, 0, p->comm));
  PetscFunctionReturn(0);
}

/* max/mean particles per rank under the current owners */
static PetscReal Imbalance(const CsphPartition *p, const PetscInt *cnt)
{
  PetscInt *load, total = 0, mx = 0;
  PetscCallAbort(PETSC_COMM_SELF, PetscCalloc1(p->nranks, &load));
  for (PetscInt c = 0; c < NCells(p); c++) {
    load[p->owner[c]] += cnt[c];
    total += cnt[c];
  }
  for (PetscMPIInt r = 0; r < p->nranks; r++) mx = PetscMax(mx, load[r]);
  PetscCallAbort(PETSC_COMM_SELF, PetscFree(load));
  return total ? (PetscReal)mx * p->nranks / (PetscReal)total : 1.0;
}

/* Particle counts per coarse cell, owners (kept unless the grid changed or the imbalance
   passed -csph_balance_threshold), logged when they change. */
static PetscErrorCode AssignOwners(CsphPartition *p, const CsphDomain *dom, const CsphStateLayout *L,
                                   const PetscReal *st, PetscInt n, PetscBool rebuilt)
{
  PetscInt  ncell = NCells(p);
  PetscInt *cnt;
  PetscReal before = 0;

  PetscFunctionBegin;
  PetscCall(PetscCalloc1(ncell, &cnt));
  for (PetscInt i = 0; i < n; i++) cnt[CoarseCell(p, &st[i * L->bs + L->x])]++;
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, cnt, ncell, MPIU_INT, MPI_SUM, p->comm));
  if (!rebuilt) before = Imbalance(p, cnt);
  /* repartition when the load is past the threshold and worse than the partitioner reached
     last time: a load it cannot balance (one particle on two ranks) is not redone every step */
  if (rebuilt || (p->balance != CSPH_BALANCE_NONE && before > p->balance_threshold && before > p->achieved)) {
    if (p->balance == CSPH_BALANCE_METIS && p->nranks > 1) PetscCall(MetisOwners(p, dom, cnt));
    else SlabOwners(p, cnt, p->balance != CSPH_BALANCE_NONE);
    p->achieved = Imbalance(p, cnt);
    if (!rebuilt) {
      p->repartitions++;
      PetscCall(PetscInfo(NULL, "csph: repartitioned (%s): imbalance %.3f -> %.3f\n", CsphBalanceNames[p->balance],
                          (double)before, (double)Imbalance(p, cnt)));
      if (p->step > 0)
        PetscCall(PetscPrintf(
          p->comm, "csph: step %" PetscInt_FMT ": load imbalance %.3f > %.3f, repartitioned (%s): %.3f\n", p->step,
          (double)before, (double)p->balance_threshold, CsphBalanceNames[p->balance], (double)Imbalance(p, cnt)));
    }
  }
  p->imbalance     = Imbalance(p, cnt);
  p->imbalance_max = PetscMax(p->imbalance_max, p->imbalance);
  PetscCall(PetscFree(cnt));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphDecompose(CsphPartition *p, const CsphDomain *dom, PetscReal hmax, CsphParticles *P)
{
  const CsphStateLayout *L = &P->layout;
  PetscReal             *st, b[2 * CSPH_DIM];
  PetscInt              *rank, n;
  PetscBool              rebuilt;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetLocalSize(P->sw, &n));
  PetscCall(DMSwarmGetField(P->sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
  for (int d = 0; d < CSPH_DIM; d++) {
    if (!CsphDomainPeriodic(dom, d)) continue;
    const PetscReal lo = dom->lo[d], Lp = dom->hi[d] - lo;
    for (PetscInt i = 0; i < n; i++) {
      PetscReal *x = &st[i * L->bs + L->x + d];
      if (*x < lo || *x >= lo + Lp) *x -= Lp * PetscFloorReal((*x - lo) / Lp);
    }
  }
  PetscCall(Extent(p, L, st, n, b));
  PetscCall(CoarseGrid(p, dom, b, hmax, &rebuilt));
  PetscCall(AssignOwners(p, dom, L, st, n, rebuilt));
  PetscCall(DMSwarmGetField(P->sw, DMSwarmField_rank, NULL, NULL, (void **)&rank));
  for (PetscInt i = 0; i < n; i++) rank[i] = p->owner[CoarseCell(p, &st[i * L->bs + L->x])];
  PetscCall(DMSwarmRestoreField(P->sw, DMSwarmField_rank, NULL, NULL, (void **)&rank));
  PetscCall(DMSwarmRestoreField(P->sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
  PetscFunctionReturn(0);
}
