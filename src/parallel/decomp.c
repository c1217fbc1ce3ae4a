/* Domain decomposition and halo.

   Particles are binned into coarse cells of side >= `reach`, the largest distance two particles
   can have at the start of a step and still interact at any stage of it (kernel support with a
   margin for growth of h, plus the relative motion allowed by the CFL limit). Each coarse cell
   has an owner rank; a particle lives on the owner of its cell and is sent as a halo ghost to
   the owners of the 8 surrounding cells (wrapping periodic sides, with the shift the receiver
   adds). The halo is a PetscSF from owned particles (roots) to ghost slots (leaves), broadcast
   at every RHS evaluation so each RK stage sees current neighbour states. */
#include <csph/sim.h>
#include <metis.h>

/* Reach of the halo in units of h_max: support 2 with 25% growth of h during a step, plus the
   relative motion of two particles, at most 2 CFL h per step. */
static PetscReal HaloReach(const CsphSim *sim, PetscReal hmax) { return hmax * (sim->kernel.support * 1.25 + 2.0 * PetscMin(sim->cfl, 1.0)); }

static inline PetscInt CoarseIndex(const CsphHalo *h, PetscInt d, PetscReal x)
{
  PetscInt i = (PetscInt)PetscFloorReal((x - h->lo[d]) / h->size[d]);
  return PetscMin(PetscMax(i, 0), h->nc[d] - 1);
}

const char *CsphBalanceNames[] = {"none", "slab", "metis", NULL};

/* Global bounding box (b[0..3] = -xlo, xhi, -ylo, yhi) and h_max of the swarm. */
static PetscErrorCode Extent(CsphSim *sim, const PetscReal *st, PetscInt n, PetscReal b[5])
{
  const PetscBool axi = sim->geom == CSPH_GEOM_AXISYMMETRIC;
  const PetscReal g   = axi ? 2.0 * PETSC_PI : 1.0;

  PetscFunctionBegin;
  b[0] = b[1] = b[2] = b[3] = PETSC_MIN_REAL;
  b[4] = 0;
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *s = &st[i * CSPH_NSTATE];
    const PetscReal  r = axi ? s[CSPH_X] : 1.0, rho = sim->w.rho0[i] * PetscExpReal(-s[CSPH_EPS]);
    b[0]               = PetscMax(b[0], -s[CSPH_X]);
    b[1]               = PetscMax(b[1], s[CSPH_X]);
    b[2]               = PetscMax(b[2], -s[CSPH_Y]);
    b[3]               = PetscMax(b[3], s[CSPH_Y]);
    b[4]               = PetscMax(b[4], PetscMin(sim->eta * PetscSqrtReal(sim->w.mass[i] / (g * rho * r)), sim->h_max));
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, b, 5, MPIU_REAL, MPIU_MAX, sim->comm));
  PetscFunctionReturn(0);
}

/* The coarse grid is kept from step to step (so is the partition) while its cells stay wider
   than the halo reach and the particles stay inside it; otherwise it is rebuilt with 20 %
   headroom in the cell size and two spare cells on every open side. Returns whether it was
   rebuilt. */
static PetscErrorCode CoarseGrid(CsphSim *sim, const PetscReal b[5], PetscBool *rebuilt)
{
  CsphHalo *h = &sim->halo;
  PetscBool ok = h->grid_valid;

  PetscFunctionBegin;
  h->reach = HaloReach(sim, b[4]);
  h->hmax  = b[4];
  for (int d = 0; d < 2 && ok; d++) {
    if (h->size[d] < h->reach && !(CsphDomainPeriodic(&sim->domain, d) && h->nc[d] == 1)) ok = PETSC_FALSE;
    if (!CsphDomainPeriodic(&sim->domain, d) && (-b[2 * d] < h->lo[d] || b[2 * d + 1] >= h->lo[d] + h->nc[d] * h->size[d])) ok = PETSC_FALSE;
  }
  *rebuilt = !ok;
  if (ok) PetscFunctionReturn(0);
  for (int d = 0; d < 2; d++) {
    const PetscReal size = 1.2 * h->reach;
    if (CsphDomainPeriodic(&sim->domain, d)) {
      PetscReal L = sim->domain.hi[d] - sim->domain.lo[d];
      h->lo[d]    = sim->domain.lo[d];
      h->nc[d]    = (PetscInt)(L / size);
      /* one cell across the period still works (images at +-L) while L covers the kernel
         support with the margin for h growth: every pair is then seen, through at most one image */
      /* a period thinner than a cell is one cell; the halo then sends as many images (+-L,
         +-2L, ...) as the kernel support with the margin for h growth needs */
      if (h->nc[d] < 1) h->nc[d] = 1;
      h->size[d] = L / h->nc[d];
    } else {
      h->size[d] = size;
      h->lo[d]   = -b[2 * d] - 2 * size;
      h->nc[d]   = (PetscInt)((b[2 * d + 1] - h->lo[d]) / size) + 3;
    }
  }
  if (h->nc[0] * h->nc[1] > h->ncap) {
    PetscCall(PetscFree(h->owner));
    h->ncap = h->nc[0] * h->nc[1];
    PetscCall(PetscMalloc1(h->ncap, &h->owner));
  }
  h->grid_valid = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/* Slab owners: contiguous runs of equal particle count along the longer direction
   (none: equal lengths instead, the unbalanced geometric split used for comparison). */
static void SlabOwners(CsphSim *sim, const PetscInt *cnt, PetscBool bycount)
{
  CsphHalo *h     = &sim->halo;
  PetscInt  ncell = h->nc[0] * h->nc[1], major = h->nc[0] >= h->nc[1] ? 0 : 1, minor = 1 - major;
  double    total = 0, cum = 0;

  for (PetscInt c = 0; c < ncell; c++) total += bycount ? cnt[c] : 1;
  for (PetscInt a = 0; a < h->nc[major]; a++) {
    for (PetscInt b = 0; b < h->nc[minor]; b++) {
      PetscInt idx[2], c, r;
      idx[major] = a; idx[minor] = b;
      c          = idx[1] * h->nc[0] + idx[0];
      double wgt = bycount ? cnt[c] : 1;
      r          = total > 0 ? (PetscInt)((cum + 0.5 * wgt) * sim->size / total) : 0;
      h->owner[c] = PetscMin(r, sim->size - 1);
      cum += wgt;
    }
  }
}

/* METIS k-way partition of the graph of non-empty coarse cells (8-neighbour adjacency,
   periodic wrap), vertex weight = particle count. Computed on rank 0 with a fixed seed and
   broadcast, so every rank (and every rerun) gets the same owners. Empty cells take the owner
   of a neighbour, so particles moving into them have a home. */
static PetscErrorCode MetisOwners(CsphSim *sim, const PetscInt *cnt)
{
  CsphHalo *h = &sim->halo;
  PetscInt  ncell = h->nc[0] * h->nc[1];

  PetscFunctionBegin;
  if (sim->rank == 0) {
    idx_t   *vid, *xadj, *adj, *vw, *part, nv = 0, ne = 0, ncon = 1, np = sim->size, obj, opt[METIS_NOPTIONS];
    PetscInt *prev;
    PetscCall(PetscMalloc1(ncell, &vid));
    for (PetscInt c = 0; c < ncell; c++) vid[c] = cnt[c] > 0 ? nv++ : -1;
    PetscCall(PetscMalloc5(nv + 1, &xadj, 8 * nv + 1, &adj, nv + 1, &vw, nv + 1, &part, ncell, &prev));
    xadj[0] = 0;
    for (PetscInt c = 0; c < ncell; c++) {
      if (vid[c] < 0) continue;
      const PetscInt ix = c % h->nc[0], iy = c / h->nc[0];
      for (PetscInt dy = -1; dy <= 1; dy++)
        for (PetscInt dx = -1; dx <= 1; dx++) {
          PetscInt j[2] = {ix + dx, iy + dy}, ok = !(dx == 0 && dy == 0);
          for (int d = 0; d < 2 && ok; d++) {
            if (j[d] >= 0 && j[d] < h->nc[d]) continue;
            if (CsphDomainPeriodic(&sim->domain, d)) j[d] = (j[d] + h->nc[d]) % h->nc[d];
            else ok = 0;
          }
          if (!ok) continue;
          PetscInt cn = j[1] * h->nc[0] + j[0], dup = 0;
          if (cn == c || vid[cn] < 0) continue;
          for (idx_t k = xadj[vid[c]]; k < ne; k++) dup |= adj[k] == vid[cn];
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
    for (PetscInt c = 0; c < ncell; c++) h->owner[c] = vid[c] >= 0 ? (PetscInt)part[vid[c]] : -1;
    /* empty cells: owner of a neighbour, one ring per sweep (deterministic) */
    for (PetscBool changed = PETSC_TRUE; changed && nv > 0;) {
      changed = PETSC_FALSE;
      PetscCall(PetscArraycpy(prev, h->owner, ncell));
      for (PetscInt c = 0; c < ncell; c++) {
        if (prev[c] >= 0) continue;
        const PetscInt ix = c % h->nc[0], iy = c / h->nc[0];
        for (PetscInt k = 0; k < 9 && h->owner[c] < 0; k++) {
          PetscInt jx = ix + k % 3 - 1, jy = iy + k / 3 - 1;
          if (jx >= 0 && jx < h->nc[0] && jy >= 0 && jy < h->nc[1] && prev[jy * h->nc[0] + jx] >= 0) h->owner[c] = prev[jy * h->nc[0] + jx];
        }
        changed = (PetscBool)(changed || h->owner[c] >= 0);
      }
    }
    for (PetscInt c = 0; c < ncell; c++) if (h->owner[c] < 0) h->owner[c] = 0;
    PetscCall(PetscFree5(xadj, adj, vw, part, prev));
    PetscCall(PetscFree(vid));
  }
  PetscCallMPI(MPI_Bcast(h->owner, (PetscMPIInt)ncell, MPIU_INT, 0, sim->comm));
  PetscFunctionReturn(0);
}

/* max/mean particles per rank under the current owners */
static PetscReal Imbalance(CsphSim *sim, const PetscInt *cnt)
{
  PetscInt *load, total = 0, mx = 0;
  PetscCallAbort(PETSC_COMM_SELF, PetscCalloc1(sim->size, &load));
  for (PetscInt c = 0; c < sim->halo.nc[0] * sim->halo.nc[1]; c++) { load[sim->halo.owner[c]] += cnt[c]; total += cnt[c]; }
  for (PetscMPIInt r = 0; r < sim->size; r++) mx = PetscMax(mx, load[r]);
  PetscCallAbort(PETSC_COMM_SELF, PetscFree(load));
  return total ? (PetscReal)mx * sim->size / (PetscReal)total : 1.0;
}

/* Particle counts per coarse cell, owners (kept unless the grid changed or the imbalance
   passed -csph_balance_threshold), logged when they change. */
static PetscErrorCode AssignOwners(CsphSim *sim, const PetscReal *st, PetscInt n, PetscBool rebuilt)
{
  CsphHalo *h     = &sim->halo;
  PetscInt  ncell = h->nc[0] * h->nc[1];
  PetscInt *cnt;
  PetscReal before = 0;

  PetscFunctionBegin;
  PetscCall(PetscCalloc1(ncell, &cnt));
  for (PetscInt i = 0; i < n; i++) {
    PetscInt ix = CoarseIndex(h, 0, st[i * CSPH_NSTATE + CSPH_X]), iy = CoarseIndex(h, 1, st[i * CSPH_NSTATE + CSPH_Y]);
    cnt[iy * h->nc[0] + ix]++;
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, cnt, ncell, MPIU_INT, MPI_SUM, sim->comm));
  if (!rebuilt) before = Imbalance(sim, cnt);
  if (rebuilt || (h->balance != CSPH_BALANCE_NONE && before > h->balance_threshold)) {
    if (h->balance == CSPH_BALANCE_METIS && sim->size > 1) PetscCall(MetisOwners(sim, cnt));
    else SlabOwners(sim, cnt, h->balance != CSPH_BALANCE_NONE);
    if (!rebuilt) {
      h->repartitions++;
      PetscCall(PetscInfo(NULL, "csph: repartitioned (%s): imbalance %.3f -> %.3f\n", CsphBalanceNames[h->balance], (double)before, (double)Imbalance(sim, cnt)));
      if (sim->steps > 0) PetscCall(PetscPrintf(sim->comm, "csph: step %" PetscInt_FMT ": load imbalance %.3f > %.3f, repartitioned (%s): %.3f\n", sim->steps, (double)before, (double)h->balance_threshold, CsphBalanceNames[h->balance], (double)Imbalance(sim, cnt)));
    }
  }
  h->imbalance     = Imbalance(sim, cnt);
  h->imbalance_max = PetscMax(h->imbalance_max, h->imbalance);
  PetscCall(PetscFree(cnt));
  PetscFunctionReturn(0);
}

/* Local particles in id order: the local layout (and so every local reduction, such as the
   error norm of an adaptive TS) is then a function of the decomposition alone, the same for an
   uninterrupted and a restarted run. */
static PetscErrorCode SortById(CsphSim *sim)
{
  PetscInt   n, *perm, *id, *ibuf, *mat;
  PetscReal *st, *mass, *rho0, *rbuf;
  PetscBool  sorted = PETSC_TRUE;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetLocalSize(sim->sw, &n));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
  for (PetscInt i = 1; i < n && sorted; i++) sorted = (PetscBool)(id[i - 1] < id[i]);
  if (sorted) {
    PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
    PetscFunctionReturn(0);
  }
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MAT, NULL, NULL, (void **)&mat));
  PetscCall(PetscMalloc3(n + 1, &perm, (size_t)CSPH_NSTATE * n + 1, &rbuf, n + 1, &ibuf));
  for (PetscInt i = 0; i < n; i++) perm[i] = i;
  PetscCall(PetscSortIntWithPermutation(n, id, perm));
  for (PetscInt k = 0; k < n; k++) PetscCall(PetscArraycpy(&rbuf[CSPH_NSTATE * k], &st[CSPH_NSTATE * perm[k]], CSPH_NSTATE));
  PetscCall(PetscArraycpy(st, rbuf, (size_t)CSPH_NSTATE * n));
  for (PetscInt k = 0; k < n; k++) rbuf[k] = mass[perm[k]];
  PetscCall(PetscArraycpy(mass, rbuf, n));
  for (PetscInt k = 0; k < n; k++) rbuf[k] = rho0[perm[k]];
  PetscCall(PetscArraycpy(rho0, rbuf, n));
  for (PetscInt k = 0; k < n; k++) ibuf[k] = mat[perm[k]];
  PetscCall(PetscArraycpy(mat, ibuf, n));
  for (PetscInt k = 0; k < n; k++) ibuf[k] = id[perm[k]];
  PetscCall(PetscArraycpy(id, ibuf, n));
  PetscCall(PetscFree3(perm, rbuf, ibuf));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MAT, NULL, NULL, (void **)&mat));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
  PetscFunctionReturn(0);
}

/* Periodic wrap, coarse grid, owners, migration to the owners (DMSwarmMigrate). */
PetscErrorCode CsphDecompose(CsphSim *sim)
{
  PetscReal *st, *mass, *rho0, b[5];
  PetscInt  *rank, n;
  PetscBool  rebuilt;
  CsphWork  *w = &sim->w;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_decomp, 0, 0, 0, 0));
  PetscCall(DMSwarmGetLocalSize(sim->sw, &n));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  for (int d = 0; d < 2; d++) {
    if (!CsphDomainPeriodic(&sim->domain, d)) continue;
    const PetscReal lo = sim->domain.lo[d], L = sim->domain.hi[d] - lo;
    for (PetscInt i = 0; i < n; i++) {
      PetscReal *x = &st[i * CSPH_NSTATE + d];
      if (*x < lo || *x >= lo + L) *x -= L * PetscFloorReal((*x - lo) / L);
    }
  }
  PetscCall(CsphWorkReserve(w, n));
  PetscCall(PetscArraycpy(w->mass, mass, n));
  PetscCall(PetscArraycpy(w->rho0, rho0, n));
  PetscCall(Extent(sim, st, n, b));
  PetscCall(CoarseGrid(sim, b, &rebuilt));
  PetscCall(AssignOwners(sim, st, n, rebuilt));
  PetscCall(DMSwarmGetField(sim->sw, DMSwarmField_rank, NULL, NULL, (void **)&rank));
  for (PetscInt i = 0; i < n; i++) {
    const CsphHalo *h = &sim->halo;
    PetscInt        ix = CoarseIndex(h, 0, st[i * CSPH_NSTATE + CSPH_X]), iy = CoarseIndex(h, 1, st[i * CSPH_NSTATE + CSPH_Y]);
    rank[i] = h->owner[iy * h->nc[0] + ix];
  }
  PetscCall(DMSwarmRestoreField(sim->sw, DMSwarmField_rank, NULL, NULL, (void **)&rank));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(PetscLogEventEnd(sim->ev_decomp, 0, 0, 0, 0));
  PetscCall(PetscLogEventBegin(sim->ev_migrate, 0, 0, 0, 0));
  PetscCall(DMSwarmMigrate(sim->sw, PETSC_TRUE));
  PetscCall(SortById(sim));
  PetscCall(PetscLogEventEnd(sim->ev_migrate, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

typedef struct {
  PetscInt dest, idx, sx, sy;
} HaloSend;

static int CmpSend(const void *a, const void *b)
{
  const HaloSend *p = (const HaloSend *)a, *q = (const HaloSend *)b;
  if (p->dest != q->dest) return p->dest < q->dest ? -1 : 1;
  if (p->idx != q->idx) return p->idx < q->idx ? -1 : 1;
  if (p->sx != q->sx) return p->sx < q->sx ? -1 : 1;
  return p->sy < q->sy ? -1 : (p->sy > q->sy);
}

/* Builds the halo SF after a migration and broadcasts the constant fields. */
PetscErrorCode CsphHaloBuild(CsphSim *sim)
{
  CsphHalo    *h = &sim->halo;
  CsphWork    *w = &sim->w;
  PetscInt     n, nsend = 0, cap, nrecv = 0;
  PetscReal   *st;
  HaloSend    *send;
  PetscMPIInt *scount, *rcount, *sdispl, *rdispl, P = sim->size;
  PetscInt    *sbuf, *rbuf;
  PetscSFNode *remote;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_decomp, 0, 0, 0, 0));
  PetscCall(DMSwarmGetLocalSize(sim->sw, &n));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  cap = 64 + n;
  PetscCall(PetscMalloc1(cap, &send));
  /* neighbour cells: +-1, or +-k images across a period of one cell thinner than the reach */
  PetscInt kmax[2] = {1, 1};
  for (int d = 0; d < 2; d++)
    if (CsphDomainPeriodic(&sim->domain, d) && h->nc[d] == 1) kmax[d] = PetscMax(1, (PetscInt)PetscCeilReal(h->reach / h->size[d]));
  HaloSend *mine;
  PetscCall(PetscMalloc1((2 * kmax[0] + 1) * (2 * kmax[1] + 1), &mine));
  for (PetscInt i = 0; i < n; i++) {
    const PetscInt ix = CoarseIndex(h, 0, st[i * CSPH_NSTATE + CSPH_X]), iy = CoarseIndex(h, 1, st[i * CSPH_NSTATE + CSPH_Y]);
    PetscInt       nm = 0;
    for (PetscInt dy = -kmax[1]; dy <= kmax[1]; dy++) {
      for (PetscInt dx = -kmax[0]; dx <= kmax[0]; dx++) {
        PetscInt j[2] = {ix + dx, iy + dy}, sh[2] = {0, 0}, ok = 1;
        for (int d = 0; d < 2; d++) {
          if (j[d] >= 0 && j[d] < h->nc[d]) continue;
          if (!CsphDomainPeriodic(&sim->domain, d)) { ok = 0; break; }
          const PetscInt q = (PetscInt)PetscFloorReal((PetscReal)j[d] / h->nc[d]);
          sh[d] = -q; /* receiver adds sh * L */
          j[d] -= q * h->nc[d];
        }
        if (!ok) continue;
        PetscInt dest = h->owner[j[1] * h->nc[0] + j[0]], dup = 0;
        if (dest == sim->rank && sh[0] == 0 && sh[1] == 0) continue;
        for (PetscInt k = 0; k < nm; k++) dup |= (mine[k].dest == dest && mine[k].sx == sh[0] && mine[k].sy == sh[1]);
        if (dup) continue;
        mine[nm].dest = dest; mine[nm].idx = i; mine[nm].sx = sh[0]; mine[nm].sy = sh[1];
        nm++;
      }
    }
    if (nsend + nm > cap) {
      HaloSend *tmp;
      cap = 2 * cap + nm;
      PetscCall(PetscMalloc1(cap, &tmp));
      PetscCall(PetscArraycpy(tmp, send, nsend));
      PetscCall(PetscFree(send));
      send = tmp;
    }
    for (PetscInt k = 0; k < nm; k++) send[nsend++] = mine[k];
  }
  PetscCall(PetscFree(mine));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  qsort(send, nsend, sizeof(HaloSend), CmpSend);

  /* who sends what to whom: counts, then (index, shift code) triples */
  PetscCall(PetscCalloc4(P, &scount, P, &rcount, P, &sdispl, P, &rdispl));
  for (PetscInt k = 0; k < nsend; k++) scount[send[k].dest] += 3;
  PetscCallMPI(MPI_Alltoall(scount, 1, MPI_INT, rcount, 1, MPI_INT, sim->comm));
  for (PetscMPIInt p = 1; p < P; p++) { sdispl[p] = sdispl[p - 1] + scount[p - 1]; rdispl[p] = rdispl[p - 1] + rcount[p - 1]; }
  nrecv = (rdispl[P - 1] + rcount[P - 1]) / 3;
  PetscCall(PetscMalloc2(3 * nsend + 1, &sbuf, 3 * nrecv + 1, &rbuf));
  for (PetscInt k = 0; k < nsend; k++) {
    sbuf[3 * k] = send[k].idx; sbuf[3 * k + 1] = send[k].sx; sbuf[3 * k + 2] = send[k].sy;
  }
  PetscCallMPI(MPI_Alltoallv(sbuf, scount, sdispl, MPIU_INT, rbuf, rcount, rdispl, MPIU_INT, sim->comm));

  PetscCall(PetscSFDestroy(&h->sf));
  PetscCall(PetscFree(h->shift));
  PetscCall(PetscFree(h->scode));
  PetscCall(PetscMalloc1(nrecv + 1, &remote));
  PetscCall(PetscMalloc1(2 * nrecv + 2, &h->shift));
  PetscCall(PetscMalloc1(nrecv + 1, &h->scode));
  for (PetscMPIInt p = 0, k = 0; p < P; p++) {
    for (PetscInt q = 0; q < rcount[p] / 3; q++, k++) {
      const PetscInt *t = &rbuf[rdispl[p] + 3 * q];
      remote[k].rank    = p;
      remote[k].index   = t[0];
      h->shift[2 * k]     = t[1] * (sim->domain.hi[0] - sim->domain.lo[0]);
      h->shift[2 * k + 1] = t[2] * (sim->domain.hi[1] - sim->domain.lo[1]);
      h->scode[k]         = CsphImageCode(t[1], t[2]);
    }
  }
  PetscCall(PetscSFCreate(sim->comm, &h->sf));
  PetscCall(PetscSFSetGraph(h->sf, n, nrecv, NULL, PETSC_COPY_VALUES, remote, PETSC_OWN_POINTER));
  PetscCall(PetscSFSetUp(h->sf));
  h->nleaf = nrecv;
  PetscCall(PetscFree2(sbuf, rbuf));
  PetscCall(PetscFree4(scount, rcount, sdispl, rdispl));
  PetscCall(PetscFree(send));

  w->nown  = n;
  w->nhalo = nrecv;
  PetscCall(CsphWorkReserve(w, n + nrecv));
  PetscCall(PetscLogEventEnd(sim->ev_decomp, 0, 0, 0, 0));
  PetscCall(CsphHaloConstants(sim));
  PetscFunctionReturn(0);
}

/* Constant per-particle fields of owned particles into the work arrays, and to the halo. */
PetscErrorCode CsphHaloConstants(CsphSim *sim)
{
  CsphWork  *w = &sim->w;
  PetscReal *mass, *rho0;
  PetscInt  *mat, *id, n = w->nown;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_halo, 0, 0, 0, 0));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MAT, NULL, NULL, (void **)&mat));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
  PetscCall(PetscArraycpy(w->mass, mass, n));
  PetscCall(PetscArraycpy(w->rho0, rho0, n));
  PetscCall(PetscArraycpy(w->mat, mat, n));
  PetscCall(PetscArraycpy(w->id, id, n));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MAT, NULL, NULL, (void **)&mat));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(PetscSFBcastBegin(sim->halo.sf, MPIU_REAL, w->mass, w->mass + n, MPI_REPLACE));
  PetscCall(PetscSFBcastBegin(sim->halo.sf, MPIU_REAL, w->rho0, w->rho0 + n, MPI_REPLACE));
  PetscCall(PetscSFBcastBegin(sim->halo.sf, MPIU_INT, w->mat, w->mat + n, MPI_REPLACE));
  PetscCall(PetscSFBcastBegin(sim->halo.sf, MPIU_INT, w->id, w->id + n, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(sim->halo.sf, MPIU_REAL, w->mass, w->mass + n, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(sim->halo.sf, MPIU_REAL, w->rho0, w->rho0 + n, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(sim->halo.sf, MPIU_INT, w->mat, w->mat + n, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(sim->halo.sf, MPIU_INT, w->id, w->id + n, MPI_REPLACE));
  PetscCall(PetscLogEventEnd(sim->ev_halo, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

/* Stage state of the halo: broadcast X (owned rows) into the ghost rows, then periodic shifts. */
PetscErrorCode CsphHaloState(CsphSim *sim, const PetscReal *X)
{
  CsphHalo  *h = &sim->halo;
  CsphWork  *w = &sim->w;
  PetscReal *g = w->st + (size_t)w->nown * CSPH_NSTATE;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_halo, 0, 0, 0, 0));
  if (h->state_type == MPI_DATATYPE_NULL) {
    PetscCallMPI(MPI_Type_contiguous(CSPH_NSTATE, MPIU_REAL, &h->state_type));
    PetscCallMPI(MPI_Type_commit(&h->state_type));
  }
  PetscCall(PetscSFBcastBegin(h->sf, h->state_type, X, g, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(h->sf, h->state_type, X, g, MPI_REPLACE));
  for (PetscInt k = 0; k < h->nleaf; k++) {
    g[k * CSPH_NSTATE + CSPH_X] += h->shift[2 * k];
    g[k * CSPH_NSTATE + CSPH_Y] += h->shift[2 * k + 1];
  }
  PetscCall(PetscLogEventEnd(sim->ev_halo, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphHaloDestroy(CsphHalo *h)
{
  PetscFunctionBegin;
  PetscCall(PetscSFDestroy(&h->sf));
  PetscCall(PetscFree(h->shift));
  PetscCall(PetscFree(h->scode));
  PetscCall(PetscFree(h->owner));
  if (h->state_type != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&h->state_type));
  if (h->grad_type != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&h->grad_type));
  PetscFunctionReturn(0);
}
