/* The halo: a PetscSF from owned particles to ghost slots on the ranks that need them
   (include/csph/halo.h). */
#include <csph/halo.h>

typedef struct {
  PetscInt dest, idx, sh[CSPH_DIM];
} HaloSend;

static int CmpSend(const void *a, const void *b)
{
  const HaloSend *p = (const HaloSend *)a, *q = (const HaloSend *)b;
  if (p->dest != q->dest) return p->dest < q->dest ? -1 : 1;
  if (p->idx != q->idx) return p->idx < q->idx ? -1 : 1;
  for (int d = 0; d < CSPH_DIM; d++)
    if (p->sh[d] != q->sh[d]) return p->sh[d] < q->sh[d] ? -1 : 1;
  return 0;
}

PetscErrorCode CsphHaloCreate(CsphHalo *h)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(h, sizeof(*h)));
  h->state_type   = MPI_DATATYPE_NULL;
  h->grad_type[0] = h->grad_type[1] = MPI_DATATYPE_NULL;
  PetscFunctionReturn(0);
}

/* Constant per-particle fields (CSPH_FIELD_F_HALO in the table) of owned particles into k, and
   to the halo slots after them. */
static PetscErrorCode HaloConstants(CsphHalo *h, CsphParticles *P, CsphConstants *k)
{
  void          *f[CSPH_NSWARMFIELDS];
  const PetscInt n = h->nown;

  PetscFunctionBegin;
  PetscCall(CsphParticlesGetFields(P, f));
  for (PetscInt c = 0; c < CSPH_NSWARMFIELDS; c++)
    if (CsphFields[c].flags & CSPH_FIELD_F_HALO)
      PetscCall(PetscMemcpy(*CsphConstantsArray(k, c), f[c], CsphFieldBytes(&CsphFields[c]) * (size_t)n));
  PetscCall(CsphParticlesRestoreFields(P, f));
  for (PetscInt c = 0; c < CSPH_NSWARMFIELDS; c++) {
    if (!(CsphFields[c].flags & CSPH_FIELD_F_HALO)) continue;
    char              *a = (char *)*CsphConstantsArray(k, c);
    const MPI_Datatype t = CsphFields[c].type == PETSC_INT ? MPIU_INT : MPIU_REAL;
    PetscCall(PetscSFBcastBegin(h->sf, t, a, a + CsphFieldBytes(&CsphFields[c]) * (size_t)n, MPI_REPLACE));
    PetscCall(PetscSFBcastEnd(h->sf, t, a, a + CsphFieldBytes(&CsphFields[c]) * (size_t)n, MPI_REPLACE));
  }
  PetscFunctionReturn(0);
}

/* Distance from x to the box of the (unwrapped) coarse cell j; the outermost cells of an open side
   reach to infinity (particles past the grid are binned into them) */
static PetscReal CellGap(const CsphPartition *p, const CsphDomain *dom, const PetscInt j[CSPH_DIM], const PetscReal *x)
{
  PetscReal g2 = 0;
  for (int d = 0; d < CSPH_DIM; d++) {
    const PetscBool per = CsphDomainPeriodic(dom, d);
    const PetscReal lo  = !per && j[d] <= 0 ? PETSC_MIN_REAL : p->lo[d] + j[d] * p->csize[d];
    const PetscReal hi  = !per && j[d] >= p->nc[d] - 1 ? PETSC_MAX_REAL : p->lo[d] + (j[d] + 1) * p->csize[d];
    const PetscReal g   = x[d] < lo ? lo - x[d] : (x[d] > hi ? x[d] - hi : 0.0);
    g2 += g * g;
  }
  return PetscSqrtReal(g2);
}

PetscErrorCode CsphHaloBuild(const CsphPartition *p, const CsphDomain *dom, CsphParticles *P, const PetscReal *hs,
                             PetscInt stride, CsphHalo *h, CsphConstants *k)
{
  const CsphStateLayout *L = &P->layout;
  PetscInt               n, nsend = 0, cap, nrecv = 0, kmax[CSPH_DIM], nblock = 1, ncell = 1, *cellof;
  PetscReal             *st, *hcell;
  HaloSend              *send, *mine;
  PetscMPIInt           *scount, *rcount, *sdispl, *rdispl, np = p->nranks;
  PetscInt              *sbuf, *rbuf;
  PetscSFNode           *remote;
  const PetscInt         rec = 1 + CSPH_DIM; /* index, shift per coordinate */

  PetscFunctionBegin;
  PetscCall(DMSwarmGetLocalSize(P->sw, &n));
  PetscCall(DMSwarmGetField(P->sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
  cap = 64 + n;
  PetscCall(PetscMalloc1(cap, &send));
  /* neighbour cells: +-1, or +-k images across a period of one cell thinner than the reach */
  for (int d = 0; d < CSPH_DIM; d++) {
    kmax[d] = 1;
    if (CsphDomainPeriodic(dom, d) && p->nc[d] == 1)
      kmax[d] = PetscMax(1, (PetscInt)PetscCeilReal(p->reach / p->csize[d]));
    nblock *= 2 * kmax[d] + 1;
  }
  PetscCall(PetscMalloc1(nblock, &mine));
  /* the largest h in each coarse cell, over all ranks */
  for (int d = 0; d < CSPH_DIM; d++) ncell *= p->nc[d];
  PetscCall(PetscCalloc1(ncell, &hcell));
  PetscCall(PetscMalloc1(n + 1, &cellof));
  if (n > h->cap_allow) {
    PetscCall(PetscFree(h->allow));
    h->cap_allow = n + n / 8 + 64;
    PetscCall(PetscMalloc1(h->cap_allow, &h->allow));
  }
  for (PetscInt i = 0; i < n; i++) {
    PetscInt c = 0;
    for (int d = CSPH_DIM - 1; d >= 0; d--) {
      const PetscInt q = (PetscInt)PetscFloorReal((st[i * L->bs + L->x + d] - p->lo[d]) / p->csize[d]);
      c                = c * p->nc[d] + PetscMin(PetscMax(q, 0), p->nc[d] - 1);
    }
    cellof[i]   = c;
    hcell[c]    = PetscMax(hcell[c], hs[i * stride]);
    h->allow[i] = CsphHaloAllow(p, hs[i * stride]);
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, hcell, ncell, MPIU_REAL, MPIU_MAX, p->comm));
  for (PetscInt i = 0; i < n; i++) {
    PetscInt ic[CSPH_DIM], nm = 0, rem0 = cellof[i];
    for (int d = 0; d < CSPH_DIM; d++) {
      ic[d] = rem0 % p->nc[d];
      rem0 /= p->nc[d];
    }
    for (PetscInt b = 0; b < nblock; b++) {
      PetscInt j[CSPH_DIM], ju[CSPH_DIM], sh[CSPH_DIM], rem = b, ok = 1, cell = 0;
      for (int d = 0; d < CSPH_DIM; d++) { /* offsets in -kmax..kmax, x fastest */
        j[d] = ju[d] = ic[d] + rem % (2 * kmax[d] + 1) - kmax[d];
        rem /= 2 * kmax[d] + 1;
        sh[d] = 0;
        if (j[d] >= 0 && j[d] < p->nc[d]) continue;
        if (!CsphDomainPeriodic(dom, d)) {
          ok = 0;
          break;
        }
        const PetscInt q = (PetscInt)PetscFloorReal((PetscReal)j[d] / p->nc[d]);
        sh[d]            = -q; /* the receiver adds sh * L */
        j[d] -= q * p->nc[d];
      }
      if (!ok) continue;
      for (int d = CSPH_DIM - 1; d >= 0; d--) cell = cell * p->nc[d] + j[d];
      PetscInt  dest = p->owner[cell], dup = 0;
      PetscBool zero = PETSC_TRUE;
      for (int d = 0; d < CSPH_DIM; d++) zero = (PetscBool)(zero && sh[d] == 0);
      if (dest == p->rank && zero) continue;
      if (hcell[cell] <= 0.0) continue; /* nobody there to reach */
      if (!(CellGap(p, dom, ju, &st[i * L->bs + L->x]) < h->allow[i] + CsphHaloAllow(p, hcell[cell]))) continue;
      for (PetscInt q = 0; q < nm && !dup; q++) {
        dup = mine[q].dest == dest;
        for (int d = 0; d < CSPH_DIM; d++) dup = dup && mine[q].sh[d] == sh[d];
      }
      if (dup) continue;
      mine[nm].dest = dest;
      mine[nm].idx  = i;
      for (int d = 0; d < CSPH_DIM; d++) mine[nm].sh[d] = sh[d];
      nm++;
    }
    if (nsend + nm > cap) {
      HaloSend *tmp;
      cap = 2 * cap + nm;
      PetscCall(PetscMalloc1(cap, &tmp));
      PetscCall(PetscArraycpy(tmp, send, nsend));
      PetscCall(PetscFree(send));
      send = tmp;
    }
    for (PetscInt q = 0; q < nm; q++) send[nsend++] = mine[q];
  }
  PetscCall(PetscFree(mine));
  PetscCall(PetscFree(hcell));
  PetscCall(PetscFree(cellof));
  PetscCall(DMSwarmRestoreField(P->sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
  qsort(send, nsend, sizeof(HaloSend), CmpSend);

  /* who sends what to whom: counts, then (index, shifts) records */
  PetscCall(PetscCalloc4(np, &scount, np, &rcount, np, &sdispl, np, &rdispl));
  for (PetscInt q = 0; q < nsend; q++) scount[send[q].dest] += rec;
  PetscCallMPI(MPI_Alltoall(scount, 1, MPI_INT, rcount, 1, MPI_INT, p->comm));
  for (PetscMPIInt r = 1; r < np; r++) {
    sdispl[r] = sdispl[r - 1] + scount[r - 1];
    rdispl[r] = rdispl[r - 1] + rcount[r - 1];
  }
  nrecv = (rdispl[np - 1] + rcount[np - 1]) / rec;
  PetscCall(PetscMalloc2(rec * nsend + 1, &sbuf, rec * nrecv + 1, &rbuf));
  for (PetscInt q = 0; q < nsend; q++) {
    sbuf[rec * q] = send[q].idx;
    for (int d = 0; d < CSPH_DIM; d++) sbuf[rec * q + 1 + d] = send[q].sh[d];
  }
  PetscCallMPI(MPI_Alltoallv(sbuf, scount, sdispl, MPIU_INT, rbuf, rcount, rdispl, MPIU_INT, p->comm));

  PetscCall(PetscSFDestroy(&h->sf));
  PetscCall(PetscFree(h->shift));
  PetscCall(PetscFree(h->scode));
  PetscCall(PetscMalloc1(nrecv + 1, &remote));
  PetscCall(PetscMalloc1(CSPH_DIM * nrecv + CSPH_DIM, &h->shift));
  PetscCall(PetscMalloc1(nrecv + 1, &h->scode));
  for (PetscMPIInt r = 0, q = 0; r < np; r++) {
    for (PetscInt m = 0; m < rcount[r] / rec; m++, q++) {
      const PetscInt *t = &rbuf[rdispl[r] + rec * m];
      remote[q].rank    = r;
      remote[q].index   = t[0];
      for (int d = 0; d < CSPH_DIM; d++) h->shift[CSPH_DIM * q + d] = t[1 + d] * (dom->hi[d] - dom->lo[d]);
      h->scode[q] = CsphImageCode(t + 1);
    }
  }
  PetscCall(PetscSFCreate(p->comm, &h->sf));
  PetscCall(PetscSFSetGraph(h->sf, n, nrecv, NULL, PETSC_COPY_VALUES, remote, PETSC_OWN_POINTER));
  PetscCall(PetscSFSetUp(h->sf));
  h->nown  = n;
  h->nleaf = nrecv;
  PetscCall(PetscFree2(sbuf, rbuf));
  PetscCall(PetscFree4(scount, rcount, sdispl, rdispl));
  PetscCall(PetscFree(send));
  PetscCall(CsphConstantsReserve(k, n + nrecv));
  PetscCall(HaloConstants(h, P, k));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphHaloState(CsphHalo *h, const CsphStateLayout *L, const PetscReal *X, PetscReal *g)
{
  PetscFunctionBegin;
  if (h->state_type == MPI_DATATYPE_NULL) {
    PetscCallMPI(MPI_Type_contiguous((PetscMPIInt)L->bs, MPIU_REAL, &h->state_type));
    PetscCallMPI(MPI_Type_commit(&h->state_type));
  }
  PetscCall(PetscSFBcastBegin(h->sf, h->state_type, X, g, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(h->sf, h->state_type, X, g, MPI_REPLACE));
  for (PetscInt q = 0; q < h->nleaf; q++)
    for (int d = 0; d < CSPH_DIM; d++) g[q * L->bs + L->x + d] += h->shift[CSPH_DIM * q + d];
  PetscFunctionReturn(0);
}

PetscErrorCode CsphHaloGrad(CsphHalo *h, void *grad, size_t bytes)
{
  PetscFunctionBegin;
  int t = 0; /* one committed type per record size */
  while (t < 1 && h->grad_type[t] != MPI_DATATYPE_NULL && h->grad_bytes[t] != bytes) t++;
  PetscCheck(h->grad_type[t] == MPI_DATATYPE_NULL || h->grad_bytes[t] == bytes, PETSC_COMM_SELF, PETSC_ERR_PLIB,
             "more than two gradient record sizes");
  if (h->grad_type[t] == MPI_DATATYPE_NULL) {
    PetscCallMPI(MPI_Type_contiguous((PetscMPIInt)(bytes / sizeof(PetscReal)), MPIU_REAL, &h->grad_type[t]));
    PetscCallMPI(MPI_Type_commit(&h->grad_type[t]));
    h->grad_bytes[t] = bytes;
  }
  PetscCall(PetscSFBcastBegin(h->sf, h->grad_type[t], grad, (char *)grad + bytes * (size_t)h->nown, MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(h->sf, h->grad_type[t], grad, (char *)grad + bytes * (size_t)h->nown, MPI_REPLACE));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphHaloDestroy(CsphHalo *h)
{
  PetscFunctionBegin;
  PetscCall(PetscSFDestroy(&h->sf));
  PetscCall(PetscFree(h->shift));
  PetscCall(PetscFree(h->scode));
  PetscCall(PetscFree(h->allow));
  h->cap_allow = 0;
  if (h->state_type != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&h->state_type));
  for (int t = 0; t < 2; t++)
    if (h->grad_type[t] != MPI_DATATYPE_NULL) PetscCallMPI(MPI_Type_free(&h->grad_type[t]));
  PetscFunctionReturn(0);
}
