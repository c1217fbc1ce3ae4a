/* The simulation object: options, set-up and destruction. The time loop is in run.c. */
#define _POSIX_C_SOURCE 200809L /* fileno, strtok_r, fsync */
#include <csph/sim.h>
#include <string.h>

PetscErrorCode CsphSimCreate(MPI_Comm comm, CsphSim **sim)
{
  CsphSim *s;

  PetscFunctionBegin;
  PetscCall(PetscCalloc1(1, &s));
  s->comm = comm;
  PetscCallMPI(MPI_Comm_rank(comm, &s->rank));
  PetscCallMPI(MPI_Comm_size(comm, &s->size));
  PetscCall(CsphHaloCreate(&s->halo));
  {
    /* stages are registered once per process, however many simulations it makes */
    static PetscBool     registered = PETSC_FALSE;
    static PetscLogStage st[2];
    static PetscLogEvent ev;
    if (!registered) {
      PetscClassId cid;
      PetscCall(PetscLogStageRegister("csph set-up", &st[0]));
      PetscCall(PetscLogStageRegister("csph time loop", &st[1]));
      PetscCall(PetscClassIdRegister("csph output", &cid));
      PetscCall(PetscLogEventRegister("csphOutput", cid, &ev));
      registered = PETSC_TRUE;
    }
    s->st_setup = st[0];
    s->st_run   = st[1];
    s->out.ev   = ev;
  }
  *sim = s;
  PetscFunctionReturn(0);
}

/* FNV-1a over the options that define the scene's particles (geometry, domain, materials,
   bodies, lattice): a checkpoint records it, and a restart with another scene is refused. */
static void Hash(unsigned long long *h, const char *s)
{
  for (const char *c = s; *c; c++) *h = (*h ^ (unsigned char)*c) * 1099511628211ULL;
  *h = (*h ^ ';') * 1099511628211ULL;
}

static PetscBool IsName(const char *t)
{
  return (PetscBool)(t[0] == '-' && !(t[1] == '.' || (t[1] >= '0' && t[1] <= '9')));
}

static PetscErrorCode Fingerprint(CsphOutput *o)
{
  static const char *prefix[] = {"csph_geometry", "csph_domain",  "csph_bc_",
                                 "csph_material", "csph_nbodies", "csph_body",
                                 "csph_dx",       "csph_lattice", NULL}; /* without the dash */
  char              *all, *save = NULL, *tok[2];
  unsigned long long h = 1469598103934665603ULL;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetAll(NULL, &all));
  /* "-name value -name -name value ...": the pairs whose name has one of the prefixes */
  tok[0] = strtok_r(all, " ", &save);
  while (tok[0]) {
    tok[1] = strtok_r(NULL, " ", &save);
    if (!IsName(tok[0])) {
      tok[0] = tok[1];
      continue;
    }
    PetscBool keep = PETSC_FALSE;
    for (int k = 0; prefix[k]; k++) keep = (PetscBool)(keep || !strncmp(tok[0] + 1, prefix[k], strlen(prefix[k])));
    if (keep) Hash(&h, tok[0]);
    if (tok[1] && !IsName(tok[1])) {
      if (keep) Hash(&h, tok[1]);
      tok[1] = strtok_r(NULL, " ", &save);
    }
    tok[0] = tok[1];
  }
  PetscCall(PetscFree(all));
  PetscCall(PetscSNPrintf(o->fingerprint, sizeof(o->fingerprint), "%016llx", h));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimSetFromOptions(CsphSim *sim)
{
  CsphStateLayout L;
  CsphStateNeeds  needs;

  PetscFunctionBegin;
  PetscCall(PetscOptionsHasHelp(NULL, &sim->help));
  PetscCall(CsphPhysicsSetFromOptions(sim->comm, &sim->ph));
  PetscCall(CsphDomainSetFromOptions(sim->comm, sim->ph.geom, &sim->dom));
  PetscCall(CsphSceneSetFromOptions(sim->comm, sim->ph.geom, &sim->ph.mats, &sim->scene));
  PetscCall(CsphPartitionSetFromOptions(sim->comm, &sim->part));
  /* the state carries what the scene's materials need: a gas run has no stress slots */
  CsphMaterialsStateNeeds(&sim->ph.mats, &needs);
  for (PetscInt i = 0; i < sim->ph.mats.nmat; i++) /* only a fluid's h follows its stretch */
    needs.stretch = (PetscBool)(needs.stretch || ((sim->ph.h_stretch > 1.0 || sim->ph.h_aniso > 1.0) &&
                                                  !sim->ph.mats.strength[i].ops.moduli));
  PetscCall(CsphStateLayoutSetUp(&L, sim->ph.energy, &needs));
  L.dual_eta    = sim->ph.dual_eta;
  sim->P.layout = L;
  PetscCall(CsphRHSCreate(sim->comm, &sim->ph, &sim->dom, &sim->P.layout, &sim->halo, &sim->rhs));
  PetscCall(CsphIntegratorSetFromOptions(sim->comm, &sim->rhs, &sim->ti));
  sim->part.support = sim->ph.kernel.support;
  sim->part.cfl     = sim->ti.cfl;
  PetscCall(CsphOutputSetFromOptions(sim->comm, sim->ti.t_end, &sim->out));
  PetscCall(Fingerprint(&sim->out));
  CsphSceneScales(&sim->scene, &sim->ph.mats, &sim->ti.scales);
  /* smoothing lengths are about eta times the spacing; below the spacing no particle has a neighbour */
  CsphRequire(sim->comm, sim->ph.h_max >= sim->ti.scales.length,
              "-csph_h_max: %g is below the smallest particle spacing %g (the particles would have no neighbours)",
              (double)sim->ph.h_max, (double)sim->ti.scales.length);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimSetUp(CsphSim *sim)
{
  CsphIntegrator *ti = &sim->ti;
  CsphLoop       *L  = &ti->loop;
  CsphDeriveCtx   dctx;
  PetscReal      *st;
  PetscInt        n;
  CsphConstants   k;

  PetscFunctionBegin;
  PetscCall(PetscLogStagePush(sim->st_setup));
  PetscCall(CsphParticlesCreate(sim->comm, &sim->P.layout, &sim->P));
  if (sim->out.restart[0]) {
    PetscCall(CsphCheckpointRead(&sim->out, &sim->P, sim->ph.mats.nmat, L));
    ti->restarted = PETSC_TRUE;
    if (!(ti->t_end > L->t))
      CsphInputError(sim->comm, "-csph_t_end: %g is not after the time of the checkpoint '%s' (t = %g)",
                     (double)ti->t_end, sim->out.restart, (double)L->t);
  } else {
    PetscCall(CsphSceneGenerate(sim->comm, &sim->scene, sim->ph.geom, &sim->ph.mats, &sim->dom, &sim->P));
    L->t     = 0;
    L->step  = 0;
    L->t_out = sim->out.output_dt;
    L->t_ck  = sim->out.checkpoint_dt;
  }
  /* the initial state is checked like every state that ends a step: its CFL step and largest h
     (for the first decomposition) */
  PetscCall(DMSwarmGetLocalSize(sim->P.sw, &n));
  PetscCall(CsphParticlesGetConstants(&sim->P, &k));
  PetscCall(DMSwarmGetField(sim->P.sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
  CsphSimDeriveCtx(sim, &dctx);
  PetscCall(CsphStepCheck(ti, &dctx, &sim->dom, n, st, &k, L->t));
  PetscCall(DMSwarmRestoreField(sim->P.sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
  PetscCall(CsphParticlesRestoreConstants(&sim->P, &k));
  PetscCall(CsphSimRedistribute(sim));
  sim->part.imbalance0 = sim->part.imbalance;
  PetscCall(PetscLogStagePop());
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimRedistribute(CsphSim *sim)
{
  CsphIntegrator *ti = &sim->ti;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(ti->ev_decomp, 0, 0, 0, 0));
  PetscCall(CsphDecompose(&sim->part, &sim->dom, ti->hmax, &sim->P));
  PetscCall(PetscLogEventEnd(ti->ev_decomp, 0, 0, 0, 0));
  PetscCall(PetscLogEventBegin(ti->ev_migrate, 0, 0, 0, 0));
  PetscCall(CsphParticlesMigrate(&sim->P));
  PetscCall(PetscLogEventEnd(ti->ev_migrate, 0, 0, 0, 0));
  PetscCall(PetscLogEventBegin(ti->ev_decomp, 0, 0, 0, 0));
  {
    /* the owned particles' h in their new order (the halo sends each only as far as it reaches);
       the view then matches the swarm again */
    CsphDeriveCtx    dctx;
    CsphConstants    k;
    PetscInt         n, bad;
    PetscReal        hmax;
    const PetscReal *st;
    PetscCall(DMSwarmGetLocalSize(sim->P.sw, &n));
    PetscCall(CsphParticlesGetConstants(&sim->P, &k));
    PetscCall(DMSwarmGetField(sim->P.sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
    CsphSimDeriveCtx(sim, &dctx);
    dctx.t = ti->loop.t;
    PetscCall(CsphViewReserve(&ti->view, n, PETSC_TRUE));
    ti->nview = n;
    CsphDerive(&dctx, n, n, st, &k, &ti->view, ti->view.rec, &hmax, &bad);
    PetscCall(DMSwarmRestoreField(sim->P.sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
    PetscCall(CsphParticlesRestoreConstants(&sim->P, &k));
    PetscCall(CsphHaloBuild(&sim->part, &sim->dom, &sim->P, n ? &ti->view.rec[0].h : NULL,
                            (PetscInt)(sizeof(CsphPart) / sizeof(PetscReal)), &sim->halo, &sim->rhs.k));
  }
  PetscCall(PetscLogEventEnd(ti->ev_decomp, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimDestroy(CsphSim **sim)
{
  CsphSim *s = *sim;

  PetscFunctionBegin;
  if (!s) PetscFunctionReturn(0);
  PetscCall(CsphOutputDestroy(&s->out));
  PetscCall(CsphIntegratorDestroy(&s->ti));
  PetscCall(CsphRHSDestroy(&s->rhs));
  PetscCall(CsphHaloDestroy(&s->halo));
  PetscCall(CsphPartitionDestroy(&s->part));
  PetscCall(CsphParticlesDestroy(&s->P));
  PetscCall(CsphPhysicsDestroy(&s->ph));
  PetscCall(PetscFree(s));
  *sim = NULL;
  PetscFunctionReturn(0);
}
