/* The simulation object: options, set-up and destruction. The time loop is in integrator/. */
#include <csph/sim.h>
#include <string.h>
#include <sys/resource.h>

/* User-input errors (PETSC_ERR_USER_INPUT) print one line "csph: error: ..." and no traceback;
   everything else goes to PETSc's traceback handler. */
static PetscErrorCode CsphErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n, PetscErrorType p, const char *mess, void *ctx)
{
  if (n == CSPH_ERR_FAIL) return n; /* reported by the time loop, once */
  if (n == CSPH_ERR_INPUT) {
    PetscMPIInt rank = 0;
    if (p == PETSC_ERROR_INITIAL) {
      if (comm != MPI_COMM_NULL && comm != PETSC_COMM_SELF) MPI_Comm_rank(comm, &rank);
      if (rank == 0) fprintf(stderr, "csph: error: %s\n", mess);
    }
    return n;
  }
  return PetscTraceBackErrorHandler(comm, line, fun, file, n, p, mess, ctx);
}

PetscErrorCode CsphErrorHandlerPush(void)
{
  PetscFunctionBegin;
  PetscCall(PetscPushErrorHandler(CsphErrorHandler, NULL));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimCreate(MPI_Comm comm, CsphSim **sim)
{
  CsphSim     *s;
  PetscClassId cid;

  PetscFunctionBegin;
  PetscCall(PetscCalloc1(1, &s));
  s->comm = comm;
  PetscCallMPI(MPI_Comm_rank(comm, &s->rank));
  PetscCallMPI(MPI_Comm_size(comm, &s->size));
  s->halo.state_type = MPI_DATATYPE_NULL;
  s->halo.grad_type  = MPI_DATATYPE_NULL;
  {
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    s->rss0 = 1024.0 * (double)ru.ru_maxrss;
  }
  /* events and stages are registered once per process, however many simulations it makes */
  static PetscBool     registered = PETSC_FALSE;
  static PetscLogEvent ev[9];
  static PetscLogStage st[2];
  if (!registered) {
    PetscCall(PetscClassIdRegister("csph", &cid));
    PetscCall(PetscLogEventRegister("csphRHS", cid, &ev[0]));
    PetscCall(PetscLogEventRegister("csphHalo", cid, &ev[1]));
    PetscCall(PetscLogEventRegister("csphDerive", cid, &ev[2]));
    PetscCall(PetscLogEventRegister("csphNeighbours", cid, &ev[3]));
    PetscCall(PetscLogEventRegister("csphPairs", cid, &ev[4]));
    PetscCall(PetscLogEventRegister("csphMigrate", cid, &ev[5]));
    PetscCall(PetscLogEventRegister("csphDecompose", cid, &ev[6]));
    PetscCall(PetscLogEventRegister("csphOutput", cid, &ev[7]));
    PetscCall(PetscLogEventRegister("csphGradients", cid, &ev[8]));
    PetscCall(PetscLogStageRegister("csph set-up", &st[0]));
    PetscCall(PetscLogStageRegister("csph time loop", &st[1]));
    registered = PETSC_TRUE;
  }
  s->ev_rhs = ev[0]; s->ev_halo = ev[1]; s->ev_derive = ev[2]; s->ev_neigh = ev[3];
  s->ev_pairs = ev[4]; s->ev_migrate = ev[5]; s->ev_decomp = ev[6]; s->ev_output = ev[7]; s->ev_grad = ev[8];
  s->st_setup = st[0]; s->st_run = st[1];
  *sim = s;
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimSetFromOptions(CsphSim *sim)
{
  PetscInt  geom = CSPH_GEOM_AXISYMMETRIC;
  char      scheme[64] = "harmonic", riemann[64] = "acoustic", kernel[64] = "cubic";
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscOptionsHasHelp(NULL, &sim->help));
  PetscOptionsBegin(sim->comm, NULL, "csph: axisymmetric contact SPH", "csph");
  PetscCall(PetscStrncpy(sim->name, "csph", sizeof(sim->name)));
  PetscCall(PetscOptionsString("-csph_name", "Case name (names the output)", "", sim->name, sim->name, sizeof(sim->name), NULL));
  PetscCall(CsphChoice(sim->comm, "-csph_geometry", "Geometry", CsphGeometryNames, &geom, NULL));
  sim->geom = (CsphGeometry)geom;
  PetscCall(PetscOptionsString("-csph_scheme", "Contact scheme: harmonic, arithmetic, geometric, parshikov2000", "", scheme, scheme, sizeof(scheme), NULL));
  PetscCall(CsphSchemeFromName(scheme, &sim->scheme));
  sim->pair = sim->geom == CSPH_GEOM_PLANAR ? CsphSchemePlanar : sim->scheme;
  PetscCall(PetscOptionsString("-csph_riemann", "Contact solver: acoustic, shock (two-shock: impedance rho (c + s w) on each wave that compresses, w its velocity jump)", "", riemann, riemann, sizeof(riemann), NULL));
  PetscCall(CsphRiemannFromName(riemann, &sim->riemann));
  sim->shock_s = 0.0;
  PetscCall(PetscOptionsReal("-csph_shock_s", "Slope s of the shock Hugoniot U_s = c + s u_p (-csph_riemann shock); 0: (gamma + 1)/2 per material, exact for strong shocks", "", sim->shock_s, &sim->shock_s, NULL));
  CsphRequire(sim, sim->shock_s >= 0, "-csph_shock_s: must be >= 0, got %g", (double)sim->shock_s);
  PetscCall(PetscOptionsString("-csph_kernel", "Smoothing kernel: cubic, wendland2", "", kernel, kernel, sizeof(kernel), NULL));
  PetscCall(CsphKernelFromName(kernel, &sim->kernel));
  sim->eta = 1.2;
  PetscCall(PetscOptionsReal("-csph_eta", "Smoothing length factor: h = eta sqrt(S), S the particle cross-section", "", sim->eta, &sim->eta, NULL));
  CsphRequire(sim, !(!(sim->eta > 0.5 && sim->eta < 4)), "-csph_eta: expected 0.5 < eta < 4, got %g", (double)sim->eta);
  sim->h_max = PETSC_MAX_REAL;
  PetscCall(PetscOptionsReal("-csph_h_max", "Largest smoothing length (near-vacuum particles would otherwise reach everything)", "", sim->h_max, &sim->h_max, NULL));
  CsphRequire(sim, sim->h_max > 0, "-csph_h_max: must be positive, got %g", (double)sim->h_max);
  sim->cfl = 0.3;
  PetscCall(PetscOptionsReal("-csph_cfl", "CFL number: dt = cfl min h/(c + |U|)", "", sim->cfl, &sim->cfl, NULL));
  CsphRequire(sim, !(!(sim->cfl > 0)), "-csph_cfl: must be positive, got %g", (double)sim->cfl);
  sim->t_end = 0.2;
  PetscCall(PetscOptionsReal("-csph_t_end", "Final time", "", sim->t_end, &sim->t_end, NULL));
  CsphRequire(sim, !(!(sim->t_end > 0)), "-csph_t_end: must be positive, got %g", (double)sim->t_end);
  sim->dt_min = 1e-12 * sim->t_end;
  PetscCall(PetscOptionsReal("-csph_dt_min", "Smallest time step before the run is stopped as failed", "", sim->dt_min, &sim->dt_min, NULL));
  sim->axis_zone = 3.0;
  PetscCall(PetscOptionsReal("-csph_axis_zone", "Near-axis zone r < zone h where parshikov2000 is used (units of h)", "", sim->axis_zone, &sim->axis_zone, NULL));
  CsphRequire(sim, !(!(sim->axis_zone >= 2.0)), "-csph_axis_zone: must be >= 2 (the kernel support, so axis ghosts only meet the parshikov2000 scheme), got %g", (double)sim->axis_zone);
  sim->axis_blend = 1.0;
  PetscCall(PetscOptionsReal("-csph_axis_blend", "Width of the blend from parshikov2000 to the conservative scheme (units of h)", "", sim->axis_blend, &sim->axis_blend, NULL));
  CsphRequire(sim, !(!(sim->axis_blend > 0)), "-csph_axis_blend: must be positive, got %g", (double)sim->axis_blend);
  /* defaults: MUSCL + correction, the most accurate per unit run time (docs/results.md) */
  sim->reconstruction = CSPH_RECON_MUSCL;
  PetscCall(CsphChoice(sim->comm, "-csph_reconstruction", "Contact states: particle values (first order) or MUSCL at the pair midpoint", CsphReconstructionNames, &sim->reconstruction, NULL));
  {
    PetscInt lim = 1;
    PetscCall(CsphChoice(sim->comm, "-csph_limiter", "MUSCL slope limiter", CsphLimiterNames, &lim, NULL));
    PetscCall(CsphLimiterFromName(CsphLimiterNames[lim], &sim->limiter));
  }
  sim->correction = CSPH_CORR_KGC;
  PetscCall(CsphChoice(sim->comm, "-csph_correction", "Kernel-gradient correction of the contact scheme (eqs. 15-17)", CsphCorrectionNames, &sim->correction, NULL));
  sim->kgc_eig_min = 0.25;
  PetscCall(PetscOptionsReal("-csph_kgc_eig_min", "Smallest eigenvalue of the correction matrix L before inversion (free-surface guard)", "", sim->kgc_eig_min, &sim->kgc_eig_min, NULL));
  CsphRequire(sim, sim->kgc_eig_min > 0 && sim->kgc_eig_min <= 1, "-csph_kgc_eig_min: expected 0 < value <= 1, got %g", (double)sim->kgc_eig_min);
  sim->energy = CSPH_ENERGY_TOTAL;
  PetscCall(CsphChoice(sim->comm, "-csph_energy", "Energy variable of the state: total (exactly conserved) or internal (positive for cold and near-vacuum gas)", CsphEnergyNames, &sim->energy, NULL));
  sim->reference[0] = 0;
  PetscCall(PetscOptionsString("-csph_reference", "Exact or reference answer, passed to scripts/csph_error through run.json", "", sim->reference, sim->reference, sizeof(sim->reference), NULL));
  PetscCall(PetscSNPrintf(sim->outdir, sizeof(sim->outdir), "output/%s", sim->name));
  PetscCall(PetscOptionsString("-csph_output", "Output folder (default output/<name>)", "", sim->outdir, sim->outdir, sizeof(sim->outdir), &set));
  sim->nsnap = 10;
  PetscCall(PetscOptionsInt("-csph_snapshots", "Number of snapshots after t = 0 (evenly spaced)", "", sim->nsnap, &sim->nsnap, NULL));
  CsphRequire(sim, !(sim->nsnap < 1), "-csph_snapshots: must be >= 1, got %" PetscInt_FMT, sim->nsnap);
  sim->output_dt = 0;
  PetscCall(PetscOptionsReal("-csph_output_dt", "Time between snapshots (0: t_end / -csph_snapshots)", "", sim->output_dt, &sim->output_dt, NULL));
  CsphRequire(sim, sim->output_dt >= 0, "-csph_output_dt: must be >= 0, got %g", (double)sim->output_dt);
  if (sim->output_dt == 0) sim->output_dt = sim->t_end / sim->nsnap;
  sim->checkpoint_dt = 0;
  PetscCall(PetscOptionsReal("-csph_checkpoint_dt", "Time between checkpoints <output>/checkpoint.h5 (0: none)", "", sim->checkpoint_dt, &sim->checkpoint_dt, NULL));
  CsphRequire(sim, sim->checkpoint_dt >= 0, "-csph_checkpoint_dt: must be >= 0, got %g", (double)sim->checkpoint_dt);
  sim->restart[0] = 0;
  PetscCall(PetscOptionsString("-csph_restart", "Checkpoint file to continue from (the case options must be given too)", "", sim->restart, sim->restart, sizeof(sim->restart), NULL));
  sim->progress_dt = 5.0;
  PetscCall(PetscOptionsReal("-csph_progress", "Wall seconds between progress lines (0: none)", "", sim->progress_dt, &sim->progress_dt, NULL));
  sim->halo.balance = CSPH_BALANCE_METIS;
  PetscCall(CsphChoice(sim->comm, "-csph_balance_type", "Load balancing of the coarse-cell decomposition", CsphBalanceNames, &sim->halo.balance, NULL));
  sim->halo.balance_threshold = 1.1;
  PetscCall(PetscOptionsReal("-csph_balance_threshold", "Repartition when max/mean particles per rank exceeds this", "", sim->halo.balance_threshold, &sim->halo.balance_threshold, NULL));
  CsphRequire(sim, sim->halo.balance_threshold >= 1.0, "-csph_balance_threshold: must be >= 1, got %g", (double)sim->halo.balance_threshold);
  PetscOptionsEnd();
  PetscCall(CsphDomainSetFromOptions(sim));
  PetscCall(CsphSceneSetFromOptions(sim));
  PetscCall(CsphTSCreate(sim));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphSimDestroy(CsphSim **sim)
{
  CsphSim *s = *sim;

  PetscFunctionBegin;
  if (!s) PetscFunctionReturn(0);
  if (s->diag) fclose(s->diag);
  PetscCall(TSDestroy(&s->ts));
  PetscCall(DMDestroy(&s->sw));
  PetscCall(CsphHaloDestroy(&s->halo));
  PetscCall(CsphWorkDestroy(&s->w));
  PetscCall(PetscFree(s->snap_times));
  PetscCall(PetscFree(s->good));
  PetscCall(PetscFree(s));
  *sim = NULL;
  PetscFunctionReturn(0);
}
