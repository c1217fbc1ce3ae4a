/* Domain sides: open, mirror wall, periodic, or the axis (r = 0 in axisymmetric geometry). */
#include <csph/sim.h>

const char *CsphBCNames[] = {"none", "wall", "periodic", "axis", NULL};

PetscErrorCode CsphDomainSetFromOptions(CsphSim *sim)
{
  CsphDomain     *d = &sim->domain;
  PetscReal       box[4];
  PetscInt        nbox = 4;
  const char     *side[2][2] = {{"-csph_bc_xlo", "-csph_bc_xhi"}, {"-csph_bc_ylo", "-csph_bc_yhi"}};
  const PetscBool axi = sim->geom == CSPH_GEOM_AXISYMMETRIC;

  PetscFunctionBegin;
  PetscOptionsBegin(sim->comm, NULL, "csph domain and boundaries", "csph");
  PetscCall(PetscOptionsRealArray("-csph_domain", "Domain box x0,x1,y0,y1 (r0,r1,z0,z1) for walls and periodic sides", "", box, &nbox, &d->set));
  if (d->set) {
    CsphRequire(sim, !(nbox != 4), "-csph_domain: expected 4 numbers x0,x1,y0,y1, got %" PetscInt_FMT, nbox);
    CsphRequire(sim, !(!(box[1] > box[0]) || !(box[3] > box[2])), "-csph_domain: empty box %g,%g,%g,%g", (double)box[0], (double)box[1], (double)box[2], (double)box[3]);
    CsphRequire(sim, !(axi && box[0] != 0.0), "-csph_domain: in axisymmetric geometry the box starts at the axis r = 0, got r0 = %g", (double)box[0]);
    d->lo[0] = box[0]; d->hi[0] = box[1]; d->lo[1] = box[2]; d->hi[1] = box[3];
  } else {
    d->lo[0] = d->lo[1] = 0.0; d->hi[0] = d->hi[1] = 0.0;
  }
  for (int k = 0; k < 2; k++) {
    for (int s = 0; s < 2; s++) {
      PetscInt  v   = (axi && k == 0 && s == 0) ? CSPH_BC_AXIS : CSPH_BC_NONE;
      PetscBool set = PETSC_FALSE;
      PetscCall(CsphChoice(sim->comm, side[k][s], "Boundary condition of this side of -csph_domain", CsphBCNames, &v, &set));
      CsphRequire(sim, !(axi && k == 0 && s == 0 && v != CSPH_BC_AXIS), "%s: the side r = 0 is the axis in axisymmetric geometry, got '%s'", side[k][s], CsphBCNames[v]);
      CsphRequire(sim, !(v == CSPH_BC_AXIS && !(axi && k == 0 && s == 0)), "%s: 'axis' is only the side r = 0 (-csph_bc_xlo) in axisymmetric geometry", side[k][s]);
      CsphRequire(sim, !(v != CSPH_BC_NONE && v != CSPH_BC_AXIS && !d->set), "%s: '%s' needs a box: set -csph_domain x0,x1,y0,y1", side[k][s], CsphBCNames[v]);
      d->bc[k][s] = (CsphBCType)v;
    }
    CsphRequire(sim, !((d->bc[k][0] == CSPH_BC_PERIODIC) != (d->bc[k][1] == CSPH_BC_PERIODIC)), "%s and %s: periodic must be set on both sides", side[k][0], side[k][1]);
  }
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

/* Mirror ghosts of owned and halo particles (and of earlier mirrors, for corners) within one
   kernel support of a wall or the axis: position reflected, normal velocity reversed. */
PetscErrorCode CsphAddMirrors(CsphSim *sim)
{
  CsphWork       *w     = &sim->w;
  const PetscReal reach = sim->kernel.support * w->hmax;
  PetscInt        n     = w->nown + w->nhalo;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < n; i++) w->key[i] = 4 * (64 * (PetscInt64)w->id[i] + (i < w->nown ? CsphImageCode(0, 0) : sim->halo.scode[i - w->nown]));
  for (int k = 0; k < 2; k++) {
    for (int s = 0; s < 2; s++) {
      if (!CsphDomainMirror(&sim->domain, k, s)) continue;
      const PetscReal wpos = s == 0 ? sim->domain.lo[k] : sim->domain.hi[k];
      PetscInt        add  = 0, m = n;
      for (PetscInt i = 0; i < n; i++) add += PetscAbsReal(w->pu[i].x[k] - wpos) < reach;
      PetscCall(CsphWorkReserve(w, n + add));
      for (PetscInt i = 0; i < n; i++) {
        if (!(PetscAbsReal(w->pu[i].x[k] - wpos) < reach)) continue;
        CsphPart *g      = &w->pu[m];
        *g               = w->pu[i];
        g->x[k]          = 2.0 * wpos - g->x[k];
        g->u[k]          = -g->u[k];
        g->src           = m;
        if (sim->geom == CSPH_GEOM_AXISYMMETRIC && k == 0) {
          /* a ghost torus keeps the cross-section S of its source at its own radius: V = S r' */
          const PetscReal rg = PetscAbsReal(g->x[0]);
          g->V *= rg / g->r;
          g->r = rg;
        }
        w->key[m]        = w->key[i] + k + 1;
        w->msrc[m]       = i;
        w->mdim[m]       = k;
        m++;
      }
      n = m;
    }
  }
  w->nmirror = n - w->nown - w->nhalo;
  w->nall    = n;
  PetscFunctionReturn(0);
}
