/* Snapshots, XDMF, diagnostics and run.json (include/csph/output.h). */
#include <csph/output.h>
#include <csph/options.h>
#include "h5rows.h"
#include <csph/stress.h>
#include <dirent.h>
#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <sys/resource.h>

/* at most this many snapshots or checkpoints per unit of t_end (a tiny interval would never end) */
#define CSPH_MAX_OUTPUTS 1e6

PetscErrorCode CsphOutputSetFromOptions(MPI_Comm comm, PetscReal t_end, CsphOutput *o)
{
  char def[PETSC_MAX_PATH_LEN];

  PetscFunctionBegin;
  o->comm = comm;
  PetscCallMPI(MPI_Comm_rank(comm, &o->rank));
  PetscCallMPI(MPI_Comm_size(comm, &o->nranks));
  {
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    o->rss0 = 1024.0 * (double)ru.ru_maxrss;
  }
  PetscOptionsBegin(comm, NULL, "csph output", "csph");
  PetscCall(CsphOptionsName("-csph_name", "Case name (names the output)", "csph", o->name, sizeof(o->name), NULL));
  PetscCall(CsphOptionsPath("-csph_reference",
                            "Exact or reference answer, passed to scripts/csph_error through run.json", "",
                            o->reference, sizeof(o->reference), NULL));
  PetscCall(PetscSNPrintf(def, sizeof(def), "output/%s", o->name));
  PetscCall(
    CsphOptionsPath("-csph_output", "Output folder (default output/<name>)", def, o->outdir, sizeof(o->outdir), NULL));
  PetscCall(CsphOptionsInt("-csph_snapshots", "Number of snapshots after t = 0 (evenly spaced)", 10, &o->nsnap, 1,
                           (PetscInt)CSPH_MAX_OUTPUTS, NULL));
  PetscCall(CsphOptionsReal("-csph_output_dt", "Time between snapshots (0: t_end / -csph_snapshots)", 0.0,
                            &o->output_dt, CSPH_NONNEGATIVE, NULL));
  CsphRequire(comm, o->output_dt == 0 || o->output_dt >= t_end / CSPH_MAX_OUTPUTS,
              "-csph_output_dt: %g gives more than %g snapshots up to t_end = %g", (double)o->output_dt,
              (double)CSPH_MAX_OUTPUTS, (double)t_end);
  if (o->output_dt == 0) o->output_dt = t_end / o->nsnap;
  PetscCall(CsphOptionsReal("-csph_checkpoint_dt", "Time between checkpoints <output>/checkpoint.h5 (0: none)", 0.0,
                            &o->checkpoint_dt, CSPH_NONNEGATIVE, NULL));
  CsphRequire(comm, o->checkpoint_dt == 0 || o->checkpoint_dt >= t_end / CSPH_MAX_OUTPUTS,
              "-csph_checkpoint_dt: %g gives more than %g checkpoints up to t_end = %g", (double)o->checkpoint_dt,
              (double)CSPH_MAX_OUTPUTS, (double)t_end);
  PetscCall(CsphOptionsPath("-csph_restart", "Checkpoint file to continue from (the case options must be given too)",
                            "", o->restart, sizeof(o->restart), NULL));
  PetscCall(CsphGaugesSetFromOptions(PetscOptionsObject, comm, &o->gauges));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOutputDestroy(CsphOutput *o)
{
  PetscFunctionBegin;
  if (o->diag) fclose(o->diag);
  o->diag = NULL;
  PetscCall(CsphGaugesDestroy(&o->gauges));
  PetscCall(PetscFree(o->snap_times));
  PetscCall(CsphViewDestroy(&o->view));
  PetscFunctionReturn(0);
}

static PetscErrorCode MkdirP(const char *path, int *err)
{
  char   buf[PETSC_MAX_PATH_LEN];
  size_t len;

  PetscFunctionBegin;
  *err = 0;
  PetscCall(PetscStrncpy(buf, path, sizeof(buf)));
  len = strlen(buf);
  for (size_t i = 1; i <= len; i++) {
    if (buf[i] == '/' || buf[i] == 0) {
      char c = buf[i];
      buf[i] = 0;
      if (mkdir(buf, 0755) && errno != EEXIST) {
        *err = errno;
        PetscFunctionReturn(0);
      }
      buf[i] = c;
    }
  }
  PetscFunctionReturn(0);
}

/* k if name is exactly a snapshot file name snap_NNNN.h5 that csph writes, else -1 */
static int SnapshotIndex(const char *name)
{
  int  k;
  char back[64];
  if (sscanf(name, "snap_%d.h5", &k) != 1 || k < 0) return -1;
  snprintf(back, sizeof(back), "snap_%04d.h5", k);
  return strcmp(back, name) ? -1 : k;
}

/* one momentum column per coordinate (3-D: momentum_z too) */
#if CSPH_DIM == 2
static const char kHeader[] =
  "step,t,dt,mass,momentum_x,momentum_y,energy,d_mass,d_momentum_x,d_momentum_y,d_energy,wall\n";
#else
static const char kHeader[] = "step,t,dt,mass,momentum_x,momentum_y,momentum_z,energy,d_mass,d_momentum_x,d_momentum_y,"
                              "d_momentum_z,d_energy,wall\n";
#endif

/* diagnostics.csv after a restart: the header and the complete rows up to the checkpoint's
   step, in order; anything else (a row cut by a crash, rows past the checkpoint) goes. */
static PetscErrorCode DiagnosticsResume(CsphOutput *o, const char *path, PetscInt step)
{
  FILE *old = fopen(path, "r");
  char  line[1024], tmp[PETSC_MAX_PATH_LEN + 48];
  FILE *f;
  long  last = -1;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  f = fopen(tmp, "w");
  PetscCheck(f, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write %s", tmp);
  fprintf(f, "# csph diagnostics of case %s: totals over all particles (mass-weighted sums; E = e + |U|^2/2)\n",
          o->name);
  fprintf(f, "# d_* are drifts since t = 0: mass and energy relative to their initial value, momentum relative to "
             "sqrt(2 M E0)\n");
  fputs(kHeader, f);
  while (old && fgets(line, sizeof(line), old)) {
    long   st;
    size_t len = strlen(line);
    if (line[0] == '#' || !strcmp(line, kHeader)) continue;
    if (len == 0 || line[len - 1] != '\n' || sscanf(line, "%ld,", &st) != 1 || st > step || st <= last) break;
    fputs(line, f);
    last = st;
  }
  if (old) fclose(old);
  fclose(f);
  PetscCheck(!rename(tmp, path), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot rename %s", tmp);
  o->diag = fopen(path, "a");
  PetscCheck(o->diag, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open %s", path);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOutputPrepare(CsphOutput *o, PetscBool restarted, const CsphLoop *loop)
{
  int  err = 0;
  char probe[PETSC_MAX_PATH_LEN + 32];

  PetscFunctionBegin;
  if (o->rank == 0) {
    PetscCall(MkdirP(o->outdir, &err));
    if (!err) {
      FILE *f;
      PetscCall(PetscSNPrintf(probe, sizeof(probe), "%s/.csph_probe", o->outdir));
      f = fopen(probe, "w");
      if (!f) err = errno;
      else {
        fclose(f);
        unlink(probe);
      }
    }
  }
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, o->comm));
  if (err) CsphInputError(o->comm, "-csph_output: cannot write to '%s' (%s)", o->outdir, strerror(err));
  if (o->rank == 0) {
    /* snapshots of an earlier run go; after a restart only those past the checkpoint */
    DIR *d = opendir(o->outdir);
    if (d) {
      struct dirent *de;
      while ((de = readdir(d))) {
        const int k = SnapshotIndex(de->d_name);
        if (k >= 0 && (!restarted || k >= o->snap)) {
          PetscCall(PetscSNPrintf(probe, sizeof(probe), "%s/%s", o->outdir, de->d_name));
          unlink(probe);
        }
      }
      closedir(d);
    }
    PetscCall(PetscSNPrintf(probe, sizeof(probe), "%s/diagnostics.csv", o->outdir));
    if (restarted) PetscCall(DiagnosticsResume(o, probe, loop->step));
    else {
      o->diag = fopen(probe, "w");
      PetscCheck(o->diag, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open %s", probe);
      fprintf(o->diag,
              "# csph diagnostics of case %s: totals over all particles (mass-weighted sums; E = e + |U|^2/2)\n",
              o->name);
      fprintf(o->diag, "# d_* are drifts since t = 0: mass and energy relative to their initial value, momentum "
                       "relative to sqrt(2 M E0)\n");
      fputs(kHeader, o->diag);
    }
  }
  PetscCall(CsphGaugesPrepare(&o->gauges, o->comm, o->outdir));
  PetscFunctionReturn(0);
}

/* The XDMF time series: every snapshot field of the table, position as the geometry. */
static PetscErrorCode WriteXDMF(CsphOutput *o, PetscInt N, const CsphStateLayout *L)
{
  char               path[PETSC_MAX_PATH_LEN + 32], tmp[PETSC_MAX_PATH_LEN + 48];
  FILE              *f;
  static const char *ntype[] = {"Float\" Precision=\"8", "Int\" Precision=\"4", "Int\" Precision=\"8"};

  PetscFunctionBegin;
  if (o->rank) PetscFunctionReturn(0);
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/%s.xmf", o->outdir, o->name));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  f = fopen(tmp, "w");
  PetscCheck(f, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write %s", tmp);
  fprintf(f, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n  <Grid Name=\"particles\" "
             "GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  for (PetscInt s = 0; s < o->snap; s++) {
    fprintf(f, "   <Grid Name=\"snap_%04d\" GridType=\"Uniform\">\n    <Time Value=\"%.17g\"/>\n", (int)s,
            (double)o->snap_times[s]);
    fprintf(f, "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%d\" NodesPerElement=\"1\"/>\n", (int)N);
    fprintf(f,
            "    <Geometry GeometryType=\"%s\">\n     <DataItem Dimensions=\"%d %d\" NumberType=\"Float\" "
            "Precision=\"8\" Format=\"HDF\">snap_%04d.h5:/position</DataItem>\n    </Geometry>\n",
            CSPH_DIM == 2 ? "XY" : "XYZ", (int)N, CSPH_DIM, (int)s);
    for (PetscInt k = 0; k < CsphNFields; k++) {
      const CsphField *fd = &CsphFields[k];
      const PetscInt   nc = CsphFieldComponents(fd, L->bs);
      if (!(fd->flags & CSPH_FIELD_F_SNAPSHOT) || !CsphFieldPresent(L, fd) || !strcmp(fd->name, "position")) continue;
      /* XDMF 2: a Vector has up to 3 components; the six of a symmetric 3-D tensor are Tensor6 */
      fprintf(f, "    <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Node\">\n", fd->name,
              nc == 1 ? "Scalar" : (nc <= 3 ? "Vector" : (nc == 6 ? "Tensor6" : "Matrix")));
      if (nc == 1)
        fprintf(f, "     <DataItem Dimensions=\"%d\" NumberType=\"%s\" Format=\"HDF\">snap_%04d.h5:/%s</DataItem>\n",
                (int)N, ntype[fd->h5], (int)s, fd->name);
      else
        fprintf(f, "     <DataItem Dimensions=\"%d %d\" NumberType=\"%s\" Format=\"HDF\">snap_%04d.h5:/%s</DataItem>\n",
                (int)N, (int)nc, ntype[fd->h5], (int)s, fd->name);
      fprintf(f, "    </Attribute>\n");
    }
    fprintf(f, "   </Grid>\n");
  }
  fprintf(f, "  </Grid>\n </Domain>\n</Xdmf>\n");
  fclose(f);
  PetscCheck(!rename(tmp, path), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot rename %s", tmp);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOutputSnapshotRows(CsphOutput *o, CsphParticles *P, const PetscReal *rows, const CsphDeriveCtx *dctx,
                                      const CsphOwnDensity *own, PetscReal t, PetscInt step)
{
  const CsphStateLayout *L = &P->layout;
  PetscInt               n, *perm, *sid, bad;
  void                  *sw[CSPH_NSWARMFIELDS];
  char                   path[PETSC_MAX_PATH_LEN + 32];
  hid_t                  file;
  long long              stp = step;
  PetscReal              hmax;
  CsphConstants          k;
  CsphDeriveCtx          dc;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(o->ev, 0, 0, 0, 0));
  PetscCall(DMSwarmGetLocalSize(P->sw, &n));
  PetscCall(CsphParticlesGetFields(P, sw));
  if (!rows) rows = (const PetscReal *)sw[CSPH_FLD_STATE];
  for (PetscInt f = 0; f < CSPH_NSWARMFIELDS; f++)
    if (CsphConstantsOffset[f]) *CsphConstantsArray(&k, f) = sw[f];
  PetscCall(CsphViewReserve(&o->view, n, PETSC_TRUE));
  dc   = *dctx;
  dc.t = t;
  CsphDerive(&dc, n, 0, rows, &k, &o->view, o->view.rec, &hmax, &bad);
  {
    /* the evolved density against the density of the particles' own volume */
    PetscReal worst = 0.0;
    for (PetscInt i = 0; i < n; i++) {
      o->view.derr[i] = own ? o->view.rho[i] / own->rho[i] - 1.0 : 0.0;
      if (own && own->interior[i]) worst = PetscMax(worst, PetscAbsReal(o->view.derr[i]));
    }
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPIU_REAL, MPIU_MAX, o->comm));
    if (worst > o->derr_worst) {
      o->derr_worst = worst;
      o->derr_time  = t;
    }
  }
#if CSPH_DIM == 2
  for (PetscInt i = 0; i < n && L->nstress > 0; i++) {
    const CsphStrength     *s = &dctx->mats->strength[k.mat[i]];
    const PetscReal        *x = &rows[i * L->bs];
    const CsphStrengthState q = CsphViewStrengthState(&o->view, L, x, i, 0.0); /* temperature reads rho, e, epsp */
    o->view.vm[i]             = CsphVonMises(&x[L->stress]);
    o->view.T[i]              = s->ops.temperature ? s->ops.temperature(s, &q) : 0.0;
  }
#endif
  PetscCall(CsphSortIds(n, k.id, &perm, &sid));
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/snap_%04" PetscInt_FMT ".h5", o->outdir, o->snap));
  PetscCall(CsphH5Create(o->comm, path, &file));
  CsphH5Attr(file, "time", H5T_NATIVE_DOUBLE, &t);
  CsphH5Attr(file, "step", H5T_NATIVE_LLONG, &stp);
  PetscCall(CsphH5WriteFields(file, CSPH_FIELD_F_SNAPSHOT, L, sw, rows, &o->view, o->rank, n, perm, sid, P->nglobal));
  PetscCall(CsphH5Commit(o->comm, file, path));
  PetscCall(PetscFree2(perm, sid));
  PetscCall(CsphParticlesRestoreFields(P, sw));
  if (o->snap >= o->snap_cap) {
    PetscReal *nt;
    o->snap_cap = 2 * o->snap_cap + 16;
    PetscCall(PetscMalloc1(o->snap_cap, &nt));
    if (o->snap) PetscCall(PetscArraycpy(nt, o->snap_times, o->snap));
    PetscCall(PetscFree(o->snap_times));
    o->snap_times = nt;
  }
  o->snap_times[o->snap++] = t;
  PetscCall(WriteXDMF(o, P->nglobal, L));
  PetscCall(PetscLogEventEnd(o->ev, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOutputSnapshot(CsphOutput *o, CsphParticles *P, const CsphDeriveCtx *dctx, const CsphOwnDensity *own,
                                  PetscReal t, PetscInt step)
{
  return CsphOutputSnapshotRows(o, P, NULL, dctx, own, t, step);
}

PetscErrorCode CsphTotalsCompute(MPI_Comm comm, const CsphStateLayout *L, PetscInt n, const PetscReal *st,
                                 const PetscReal *mass, CsphTotals *t)
{
  PetscReal s[CSPH_DIM + 2];

  PetscFunctionBegin;
  PetscCall(PetscArrayzero(s, CSPH_DIM + 2));
  for (PetscInt i = 0; i < n; i++) {
    const PetscReal m = mass[i], *x = &st[i * L->bs];
    s[0] += m;
    for (int d = 0; d < CSPH_DIM; d++) s[1 + d] += m * x[L->u + d];
    s[CSPH_DIM + 1] += m * (x[L->E] + (L->energy == CSPH_ENERGY_INTERNAL ? CsphStateKinetic(L, x) : 0.0));
  }
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, s, CSPH_DIM + 2, MPIU_REAL, MPIU_SUM, comm));
  t->mass = s[0];
  for (int d = 0; d < CSPH_DIM; d++) t->mom[d] = s[1 + d];
  t->energy = s[CSPH_DIM + 1];
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOutputDiagnostics(CsphOutput *o, CsphParticles *P, PetscReal t, PetscReal dt, PetscInt step,
                                     PetscLogDouble wall)
{
  CsphTotals tt;
  PetscReal *st, *mass;
  PetscInt   n;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetLocalSize(P->sw, &n));
  PetscCall(DMSwarmGetField(P->sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
  PetscCall(DMSwarmGetField(P->sw, CsphFields[CSPH_FLD_MASS].name, NULL, NULL, (void **)&mass));
  PetscCall(CsphTotalsCompute(o->comm, &P->layout, n, st, mass, &tt));
  PetscCall(DMSwarmRestoreField(P->sw, CsphFields[CSPH_FLD_MASS].name, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmRestoreField(P->sw, CsphFields[CSPH_FLD_STATE].name, NULL, NULL, (void **)&st));
  if (step == 0) o->tot0 = tt;
  o->tot_last = tt;
  if (o->rank == 0 && o->diag) {
    const CsphTotals *t0 = &o->tot0;
    PetscReal         ps = PetscSqrtReal(2.0 * t0->mass * PetscAbsReal(t0->energy));
    if (ps == 0) ps = 1.0;
    fprintf(o->diag, "%" PetscInt_FMT ",%.17g,%.17g,%.17g", step, (double)t, (double)dt, (double)tt.mass);
    for (int d = 0; d < CSPH_DIM; d++) fprintf(o->diag, ",%.17g", (double)tt.mom[d]);
    fprintf(o->diag, ",%.17g,%.6e", (double)tt.energy, (double)((tt.mass - t0->mass) / t0->mass));
    for (int d = 0; d < CSPH_DIM; d++) fprintf(o->diag, ",%.6e", (double)((tt.mom[d] - t0->mom[d]) / ps));
    fprintf(o->diag, ",%.6e,%.3f\n",
            (double)(t0->energy != 0 ? (tt.energy - t0->energy) / PetscAbsReal(t0->energy) : tt.energy), (double)wall);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOutputFinish(CsphOutput *o, const CsphRunSummary *s)
{
  char   path[PETSC_MAX_PATH_LEN + 32], tmp[PETSC_MAX_PATH_LEN + 48];
  double mem[2];

  PetscFunctionBegin;
  {
    /* memory per particle: growth of the peak resident set since start-up, summed over ranks */
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    mem[0] = 1024.0 * (double)ru.ru_maxrss - o->rss0;
    mem[1] = 1024.0 * (double)ru.ru_maxrss;
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, mem, 2, MPI_DOUBLE, MPI_SUM, o->comm));
  }
  if (o->rank) PetscFunctionReturn(0);
  if (o->diag) {
    fclose(o->diag);
    o->diag = NULL;
  }
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/run.json", o->outdir));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  {
    FILE             *f = fopen(tmp, "w");
    const CsphTotals *a = &o->tot0, *b = &o->tot_last;
    PetscCheck(f, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write %s", tmp);
    fprintf(f, "{\n  \"status\": \"%s\",\n", s->status);
    fprintf(f,
            "  \"case\": \"%s\",\n  \"geometry\": \"%s\",\n  \"scheme\": \"%s\",\n  \"kernel\": \"%s\",\n  "
            "\"particles\": %d,\n  \"ranks\": %d,\n  \"steps\": %d,\n",
            o->name, s->geometry, s->scheme, s->kernel, (int)s->particles, (int)o->nranks, (int)s->steps);
    fprintf(f,
            "  \"t_end\": %.17g,\n  \"wall_seconds\": %.6f,\n  \"snapshots\": %d,\n  \"energy_drift\": %.6e,\n  "
            "\"reference\": \"%s\",\n  \"xdmf\": \"%s.xmf\",\n",
            (double)s->t, (double)s->wall, (int)o->snap,
            (double)(a->energy != 0 ? (b->energy - a->energy) / PetscAbsReal(a->energy) : 0), o->reference, o->name);
    fprintf(f,
            "  \"balance\": \"%s\",\n  \"imbalance_initial\": %.4f,\n  \"imbalance_final\": %.4f,\n  "
            "\"imbalance_max\": %.4f,\n  \"repartitions\": %d,\n  \"step_retries\": %d,\n",
            s->balance, (double)s->imbalance0, (double)s->imbalance, (double)s->imbalance_max, (int)s->repartitions,
            (int)s->retries);
    fprintf(f,
            "  \"density_error_worst\": %.6e,\n  \"density_error_worst_time\": %.9g,\n  "
            "\"particle_steps_per_second_per_core\": %.6e,\n  \"peak_rss_bytes\": %.0f,\n  \"bytes_per_particle\": "
            "%.1f",
            (double)o->derr_worst, (double)o->derr_time,
            s->wall > 0 ? (double)s->particles * s->steps_segment / (s->wall * o->nranks) : 0.0, mem[1],
            mem[0] / (double)s->particles);
    CsphGaugesJSON(&o->gauges, f);
    fprintf(f, "\n}\n");
    fclose(f);
  }
  PetscCheck(!rename(tmp, path), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot rename %s", tmp);
  PetscFunctionReturn(0);
}
