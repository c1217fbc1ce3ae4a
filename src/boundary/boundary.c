/* Domain sides: open, mirror wall (free slip, no slip), symmetry plane, periodic, or the axis (r = 0 in
   axisymmetric geometry). */
#include <csph/boundary.h>
#include <csph/options.h>

const char *CsphBCNames[] = {"none", "wall", "periodic", "axis", "noslip", "symmetry", NULL};

PetscErrorCode CsphDomainSetFromOptions(MPI_Comm comm, const CsphGeometry *geom, CsphDomain *d)
{
  static const char *axes = "xyz";
  PetscReal          box[2 * CSPH_DIM];
  PetscInt           nbox = 2 * CSPH_DIM;
  const PetscBool    axi  = geom->axis;

  PetscFunctionBegin;
  PetscOptionsBegin(comm, NULL, "csph domain and boundaries", "csph");
  PetscCall(CsphOptionsRealArray("-csph_domain",
                                 CSPH_DIM == 2 ? "Domain box x0,x1,y0,y1 (r0,r1,z0,z1) for walls and periodic sides"
                                               : "Domain box x0,x1,y0,y1,z0,z1 for walls and periodic sides",
                                 box, 0, &nbox, CSPH_ANY, &d->set));
  for (int k = 0; k < CSPH_DIM; k++) {
    if (d->set) {
      CsphRequire(comm, box[2 * k + 1] > box[2 * k], "-csph_domain: empty box along %c: %g,%g", axes[k],
                  (double)box[2 * k], (double)box[2 * k + 1]);
      d->lo[k] = box[2 * k];
      d->hi[k] = box[2 * k + 1];
    } else d->lo[k] = d->hi[k] = 0.0;
  }
  CsphRequire(comm, !(axi && d->set && box[0] != 0.0),
              "-csph_domain: in axisymmetric geometry the box starts at the axis r = 0, got r0 = %g", (double)box[0]);
  for (int k = 0; k < CSPH_DIM; k++) {
    char side[2][32];
    for (int s = 0; s < 2; s++) {
      const PetscBool is_axis = (PetscBool)(axi && k == 0 && s == 0);
      PetscInt        v       = is_axis ? CSPH_BC_AXIS : CSPH_BC_NONE;
      PetscCall(PetscSNPrintf(side[s], sizeof(side[s]), "-csph_bc_%c%s", axes[k], s ? "hi" : "lo"));
      PetscCall(CsphOptionsChoice(side[s], "Boundary condition of this side of -csph_domain", CsphBCNames, &v, NULL));
      CsphRequire(comm, !(is_axis && v != CSPH_BC_AXIS),
                  "%s: the side r = 0 is the axis in axisymmetric geometry, got '%s'", side[s], CsphBCNames[v]);
      CsphRequire(comm, !(v == CSPH_BC_AXIS && !is_axis),
                  "%s: 'axis' is only the side r = 0 (-csph_bc_xlo) in axisymmetric geometry", side[s]);
      CsphRequire(comm, !(v != CSPH_BC_NONE && v != CSPH_BC_AXIS && !d->set), "%s: '%s' needs a box: set -csph_domain",
                  side[s], CsphBCNames[v]);
      d->bc[k][s] = (CsphBCType)v;
    }
    CsphRequire(comm, !((d->bc[k][0] == CSPH_BC_PERIODIC) != (d->bc[k][1] == CSPH_BC_PERIODIC)),
                "%s and %s: periodic must be set on both sides", side[0], side[1]);
  }
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

#define GROW(p, nold, nnew) \
  do { \
    void *q_; \
    PetscCall(PetscMalloc(sizeof(*(p)) * (size_t)(nnew), &q_)); \
    if (nold && (p)) PetscCall(PetscMemcpy(q_, (p), sizeof(*(p)) * (size_t)(nold))); \
    PetscCall(PetscFree(p)); \
    (p) = q_; \
  } while (0)

PetscErrorCode CsphRecordsReserve(CsphRecords *r, PetscInt n)
{
  PetscFunctionBegin;
  if (n <= r->cap) PetscFunctionReturn(0);
  const PetscInt cap = n + n / 8 + 64; /* modest headroom: halo and mirror counts change little between steps */
  GROW(r->p, r->cap, cap);
  GROW(r->key, r->cap, cap);
  GROW(r->msrc, r->cap, cap);
  GROW(r->mdim, r->cap, cap);
  GROW(r->mbc, r->cap, cap);
  r->cap = cap;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphRecordsDestroy(CsphRecords *r)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(r->p));
  PetscCall(PetscFree(r->key));
  PetscCall(PetscFree(r->msrc));
  PetscCall(PetscFree(r->mdim));
  PetscCall(PetscFree(r->mbc));
  r->cap = r->n = 0;
  PetscFunctionReturn(0);
}

/* whether record p's image across the plane x_k = wpos can be within the support of any particle */
static inline PetscBool InReach(const CsphPart *p, int k, PetscReal wpos, PetscReal support, PetscReal hmax)
{
  return (PetscBool)(PetscAbsReal(p->x[k] - wpos) < 0.5 * support * (p->h + hmax));
}

PetscErrorCode CsphAddMirrors(const CsphDomain *d, const CsphGeometry *geom, const CsphStateLayout *L,
                              PetscReal support, PetscReal hmax, CsphRecords *r)
{
  PetscInt         n  = r->nown + r->nhalo;
  const CsphParity pu = L->block[1].parity; /* velocity */

  PetscFunctionBegin;
  for (int k = 0; k < CSPH_DIM; k++) {
    for (int s = 0; s < 2; s++) {
      if (!CsphDomainMirror(d, k, s)) continue;
      const PetscReal wpos = s == 0 ? d->lo[k] : d->hi[k];
      PetscInt        add = 0, m = n;
      for (PetscInt i = 0; i < n; i++) add += InReach(&r->p[i], k, wpos, support, hmax);
      PetscCall(CsphRecordsReserve(r, n + add));
      for (PetscInt i = 0; i < n; i++) {
        if (!InReach(&r->p[i], k, wpos, support, hmax)) continue;
        CsphPart *g = &r->p[m];
        *g          = r->p[i];
        g->x[k]     = 2.0 * wpos - g->x[k];
        if (d->bc[k][s] == CSPH_BC_NOSLIP)
          for (int q = 0; q < CSPH_DIM; q++) g->u[q] = -g->u[q];
        else CsphParityReflect(pu, k, g->u);
        g->src = m;
        geom->mirror(k, g);
        r->key[m]  = r->key[i] + (1 << k);
        r->msrc[m] = i;
        r->mdim[m] = k;
        r->mbc[m]  = d->bc[k][s];
        m++;
      }
      n = m;
    }
  }
  r->nmirror = n - r->nown - r->nhalo;
  r->n       = n;
  PetscFunctionReturn(0);
}
