/* Domain decomposition and halo.

   Particles are binned into coarse cells of side >= `reach`, the largest distance two particles
   can have at the start of a step and still interact at any stage of it (kernel support with a
   margin for growth of h, plus the relative motion allowed by the CFL limit). Each coarse cell
   has an owner rank; a particle lives on the owner of its cell and is sent as a halo ghost to
   the owners of the 8 surrounding cells (wrapping periodic sides, with the shift the receiver
   adds). The halo is a PetscSF from owned particles (roots) to ghost slots (leaves), broadcast
   at every RHS evaluation so each RK stage sees current neighbour states. */
#include <csph/sim.h>

/* Reach of the halo in units of h_max: support 2 with 25% growth of h during a step, plus the
   relative motion of two particles, at most 2 CFL h per step. */
static PetscReal HaloReach(const CsphSim *sim, PetscReal hmax) { return hmax * (sim->kernel.support * 1.25 + 2.0 * PetscMin(sim->cfl, 1.0)); }

static inline PetscInt CoarseIndex(const CsphHalo *h, PetscInt d, PetscReal x)
{
  PetscInt i = (PetscInt)PetscFloorReal((x - h->lo[d]) / h->size[d]);
  return PetscMin(PetscMax(i, 0), h->nc[d] - 1);
}

/* Coarse grid from the global bounding box, h_max and the periodic sides. */
static PetscErrorCode CoarseGrid(CsphSim *sim, const PetscReal *st, PetscInt n)
{
  CsphHalo       *h   = &sim->halo;
  const PetscBool axi = sim->geom == CSPH_GEOM_AXISYMMETRIC;
  const PetscReal g   = axi ? 2.0 * PETSC_PI : 1.0;
  PetscReal       b[5] = {PETSC_MAX_REAL, PETSC_MAX_REAL, PETSC_MAX_REAL, PETSC_MAX_REAL, 0}; /* -xlo, -ylo... as max */
  PetscReal       hmax;

  PetscFunctionBegin;
  b[0] = b[1] = b[2] = b[3] = PETSC_MIN_REAL;
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal *s = &st[i * CSPH_NSTATE];
    const PetscReal  r = axi ? s[CSPH_X] : 1.0, rho = sim->w.rho0[i] * PetscExpReal(-s[CSPH_EPS]);
    b[0]               = PetscMax(b[0], -s[CSPH_X]);
    b[1]               = PetscMax(b[1], s[CSPH_X]);
    b[2]               = PetscMax(b[2], -s[CSPH_Y]);
    b[3]               = PetscMax(b[3], s[CSPH_Y]);
    b[4]               = PetscMax(b[4], sim->eta * PetscSqrtReal(sim->w.mass[i] / (g * rho * r)));
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, b, 5, MPIU_REAL, MPIU_MAX, sim->comm));
  hmax     = b[4];
  h->reach = HaloReach(sim, hmax);
  for (int d = 0; d < 2; d++) {
    PetscReal lo = -b[2 * d], hi = b[2 * d + 1];
    if (CsphDomainPeriodic(&sim->domain, d)) {
      PetscReal L = sim->domain.hi[d] - sim->domain.lo[d];
      h->lo[d]    = sim->domain.lo[d];
      h->nc[d]    = (PetscInt)(L / h->reach);
      if (h->nc[d] < 1) CsphInputError(sim->comm, "periodic length %g in direction %d is shorter than the halo reach %g (about 3 kernel supports): widen -csph_domain", (double)L, d, (double)h->reach);
      h->size[d] = L / h->nc[d];
    } else {
      h->lo[d]   = lo;
      h->size[d] = h->reach;
      h->nc[d]   = (PetscInt)((hi - lo) / h->reach) + 1;
    }
  }
  PetscFunctionReturn(0);
}

/* Owners of coarse cells: contiguous runs of equal particle count along the longer direction.
   (The METIS partition of the cell graph replaces this in the load-balancing issue.) */
static PetscErrorCode AssignOwners(CsphSim *sim, const PetscReal *st, PetscInt n)
{
  CsphHalo *h     = &sim->halo;
  PetscInt  ncell = h->nc[0] * h->nc[1], major = h->nc[0] >= h->nc[1] ? 0 : 1, minor = 1 - major;
  PetscInt *cnt, total = 0, cum = 0;

  PetscFunctionBegin;
  if (ncell > h->ncap) {
    PetscCall(PetscFree(h->owner));
    h->ncap = ncell;
    PetscCall(PetscMalloc1(ncell, &h->owner));
  }
  PetscCall(PetscCalloc1(ncell, &cnt));
  for (PetscInt i = 0; i < n; i++) {
    PetscInt ix = CoarseIndex(h, 0, st[i * CSPH_NSTATE + CSPH_X]), iy = CoarseIndex(h, 1, st[i * CSPH_NSTATE + CSPH_Y]);
    cnt[iy * h->nc[0] + ix]++;
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, cnt, ncell, MPIU_INT, MPI_SUM, sim->comm));
  for (PetscInt c = 0; c < ncell; c++) total += cnt[c];
  for (PetscInt a = 0; a < h->nc[major]; a++) {
    for (PetscInt b = 0; b < h->nc[minor]; b++) {
      PetscInt idx[2], c, r;
      idx[major] = a; idx[minor] = b;
      c          = idx[1] * h->nc[0] + idx[0];
      r          = total ? (PetscInt)(((double)cum + 0.5 * cnt[c]) * sim->size / (double)total) : 0;
      h->owner[c] = PetscMin(r, sim->size - 1);
      cum += cnt[c];
    }
  }
  PetscCall(PetscFree(cnt));
  PetscFunctionReturn(0);
}

/* Periodic wrap, new coarse grid and owners, migration to the owners (DMSwarmMigrate). */
PetscErrorCode CsphDecompose(CsphSim *sim)
{
  PetscReal *st, *mass, *rho0;
  PetscInt  *rank, n;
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
  PetscCall(CoarseGrid(sim, st, n));
  PetscCall(AssignOwners(sim, st, n));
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
  for (PetscInt i = 0; i < n; i++) {
    const PetscInt ix = CoarseIndex(h, 0, st[i * CSPH_NSTATE + CSPH_X]), iy = CoarseIndex(h, 1, st[i * CSPH_NSTATE + CSPH_Y]);
    HaloSend       mine[9];
    PetscInt       nm = 0;
    for (PetscInt dy = -1; dy <= 1; dy++) {
      for (PetscInt dx = -1; dx <= 1; dx++) {
        PetscInt j[2] = {ix + dx, iy + dy}, sh[2] = {0, 0}, ok = 1;
        for (int d = 0; d < 2; d++) {
          if (j[d] >= 0 && j[d] < h->nc[d]) continue;
          if (!CsphDomainPeriodic(&sim->domain, d)) { ok = 0; break; }
          sh[d] = j[d] < 0 ? 1 : -1; /* receiver adds sh * L */
          j[d]  = (j[d] + h->nc[d]) % h->nc[d];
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
  PetscCall(PetscMalloc1(nrecv + 1, &remote));
  PetscCall(PetscMalloc1(2 * nrecv + 2, &h->shift));
  for (PetscMPIInt p = 0, k = 0; p < P; p++) {
    for (PetscInt q = 0; q < rcount[p] / 3; q++, k++) {
      const PetscInt *t = &rbuf[rdispl[p] + 3 * q];
      remote[k].rank    = p;
      remote[k].index   = t[0];
      h->shift[2 * k]     = t[1] * (sim->domain.hi[0] - sim->domain.lo[0]);
      h->shift[2 * k + 1] = t[2] * (sim->domain.hi[1] - sim->domain.lo[1]);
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
  PetscCall(PetscFree(h->owner));
  if (h->state_type != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&h->state_type));
  PetscFunctionReturn(0);
}
