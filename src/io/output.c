/* Output: one HDF5 file per snapshot (written collectively, rows ordered by particle id so the
   files do not depend on the rank count), an XDMF time series for ParaView's XDMF reader, a
   per-step diagnostics table and run.json with the run's figures. Files are written under a
   temporary name and renamed, so a crash never leaves a half-written one behind. */
#include <csph/sim.h>
#include "h5rows.h"
#include <dirent.h>
#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <sys/resource.h>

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
      if (mkdir(buf, 0755) && errno != EEXIST) { *err = errno; PetscFunctionReturn(0); }
      buf[i] = c;
    }
  }
  PetscFunctionReturn(0);
}

/* Creates the output folder and checks it is writable; only then removes the snapshots of an
   earlier run there. Called after every option has been validated. */
PetscErrorCode CsphOutputPrepare(CsphSim *sim)
{
  int  err = 0;
  char probe[PETSC_MAX_PATH_LEN + 32];

  PetscFunctionBegin;
  if (sim->rank == 0) {
    PetscCall(MkdirP(sim->outdir, &err));
    if (!err) {
      FILE *f;
      PetscCall(PetscSNPrintf(probe, sizeof(probe), "%s/.csph_probe", sim->outdir));
      f = fopen(probe, "w");
      if (!f) err = errno;
      else { fclose(f); unlink(probe); }
    }
  }
  PetscCallMPI(MPI_Bcast(&err, 1, MPI_INT, 0, sim->comm));
  if (err) CsphInputError(sim->comm, "-csph_output: cannot write to '%s' (%s)", sim->outdir, strerror(err));
  if (sim->rank == 0) {
    /* snapshots of an earlier run go; after a restart only those past the checkpoint */
    DIR *d = opendir(sim->outdir);
    if (d) {
      struct dirent *de;
      while ((de = readdir(d))) {
        int k;
        if (sscanf(de->d_name, "snap_%d.h5", &k) == 1 && (!sim->restarted || k >= sim->snap)) {
          PetscCall(PetscSNPrintf(probe, sizeof(probe), "%s/%s", sim->outdir, de->d_name));
          unlink(probe);
        }
      }
      closedir(d);
    }
    PetscCall(PetscSNPrintf(probe, sizeof(probe), "%s/diagnostics.csv", sim->outdir));
    if (sim->restarted) {
      /* keep the rows up to the checkpoint's step, continue from there */
      FILE *old = fopen(probe, "r");
      char  line[1024];
      sim->diag = fopen(probe, "r+");
      if (old && sim->diag) {
        long keep = 0;
        while (fgets(line, sizeof(line), old)) {
          long st;
          if (line[0] == '#' || line[0] == 's' || (sscanf(line, "%ld,", &st) == 1 && st <= sim->loop.step)) keep = ftell(old);
          else break;
        }
        fclose(old);
        PetscCheck(!ftruncate(fileno(sim->diag), keep), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot truncate %s", probe);
        fseek(sim->diag, 0, SEEK_END);
        PetscFunctionReturn(0);
      }
      if (old) fclose(old);
      if (sim->diag) fclose(sim->diag);
    }
    sim->diag = fopen(probe, "w");
    PetscCheck(sim->diag, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot open %s", probe);
    fprintf(sim->diag, "# csph diagnostics of case %s: totals over all particles (mass-weighted sums; E = e + |U|^2/2)\n", sim->name);
    fprintf(sim->diag, "# d_* are drifts since t = 0: mass and energy relative to their initial value, momentum relative to sqrt(2 M E0)\n");
    fprintf(sim->diag, "step,t,dt,mass,momentum_x,momentum_y,energy,d_mass,d_momentum_x,d_momentum_y,d_energy,wall\n");
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode WriteXDMF(CsphSim *sim)
{
  char  path[PETSC_MAX_PATH_LEN + 32], tmp[PETSC_MAX_PATH_LEN + 48];
  FILE *f;
  const PetscInt N = sim->nglobal;
  static const char *scal[] = {"density", "pressure", "internal_energy", "mass", "h"};

  PetscFunctionBegin;
  if (sim->rank) PetscFunctionReturn(0);
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/%s.xmf", sim->outdir, sim->name));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  f = fopen(tmp, "w");
  PetscCheck(f, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write %s", tmp);
  fprintf(f, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  for (PetscInt s = 0; s < sim->snap; s++) {
    char h5[64];
    PetscCall(PetscSNPrintf(h5, sizeof(h5), "snap_%04" PetscInt_FMT ".h5", s));
    fprintf(f, "   <Grid Name=\"snap_%04d\" GridType=\"Uniform\">\n    <Time Value=\"%.17g\"/>\n", (int)s, (double)sim->snap_times[s]);
    fprintf(f, "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%d\" NodesPerElement=\"1\"/>\n", (int)N);
    fprintf(f, "    <Geometry GeometryType=\"XY\">\n     <DataItem Dimensions=\"%d 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:/position</DataItem>\n    </Geometry>\n", (int)N, h5);
    fprintf(f, "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n     <DataItem Dimensions=\"%d 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:/velocity</DataItem>\n    </Attribute>\n", (int)N, h5);
    for (size_t k = 0; k < sizeof(scal) / sizeof(scal[0]); k++)
      fprintf(f, "    <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Node\">\n     <DataItem Dimensions=\"%d\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:/%s</DataItem>\n    </Attribute>\n", scal[k], (int)N, h5, scal[k]);
    fprintf(f, "    <Attribute Name=\"material\" AttributeType=\"Scalar\" Center=\"Node\">\n     <DataItem Dimensions=\"%d\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">%s:/material</DataItem>\n    </Attribute>\n", (int)N, h5);
    fprintf(f, "    <Attribute Name=\"rank\" AttributeType=\"Scalar\" Center=\"Node\">\n     <DataItem Dimensions=\"%d\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">%s:/rank</DataItem>\n    </Attribute>\n", (int)N, h5);
    fprintf(f, "    <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">\n     <DataItem Dimensions=\"%d\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">%s:/id</DataItem>\n    </Attribute>\n", (int)N, h5);
    fprintf(f, "   </Grid>\n");
  }
  fprintf(f, "  </Grid>\n </Domain>\n</Xdmf>\n");
  fclose(f);
  PetscCheck(!rename(tmp, path), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot rename %s", tmp);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOutputSnapshot(CsphSim *sim, PetscReal t, PetscInt step)
{
  CsphWork  *w = &sim->w;
  PetscInt   n = w->nown;
  PetscReal *st, *pos, *vel, *sc[5];
  int       *mat, *rank;
  long long *id;
  char       path[PETSC_MAX_PATH_LEN + 32];
  hid_t      file, fs1, fs2;
  long long  stp = step;
  PetscInt  *perm, *sid;

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_output, 0, 0, 0, 0));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(PetscArraycpy(w->st, st, (size_t)n * CSPH_NSTATE));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(CsphDerive(sim, n));
  PetscCall(PetscMalloc2(2 * n + 1, &pos, 2 * n + 1, &vel));
  for (int k = 0; k < 5; k++) PetscCall(PetscMalloc1(n + 1, &sc[k]));
  PetscCall(PetscMalloc3(n + 1, &mat, n + 1, &rank, n + 1, &id));
  PetscCall(PetscMalloc2(n + 1, &perm, n + 1, &sid));
  for (PetscInt i = 0; i < n; i++) perm[i] = i;
  PetscCall(PetscSortIntWithPermutation(n, w->id, perm));
  for (PetscInt k = 0; k < n; k++) {
    const PetscInt  i = perm[k];
    const CsphPart *p = &w->pu[i];
    sid[k]            = w->id[i];
    pos[2 * k] = p->x[0]; pos[2 * k + 1] = p->x[1];
    vel[2 * k] = p->u[0]; vel[2 * k + 1] = p->u[1];
    sc[0][k] = p->rho; sc[1][k] = p->P; sc[2][k] = w->e[i]; sc[3][k] = w->mass[i]; sc[4][k] = p->h;
    mat[k] = (int)w->mat[i]; rank[k] = sim->rank; id[k] = w->id[i];
  }
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/snap_%04" PetscInt_FMT ".h5", sim->outdir, sim->snap));
  PetscCall(CsphH5Create(sim->comm, path, &file));
  CsphH5Attr(file, "time", H5T_NATIVE_DOUBLE, &t);
  CsphH5Attr(file, "step", H5T_NATIVE_LLONG, &stp);
  fs1 = CsphH5RowSpace(sid, n, 1, sim->nglobal);
  fs2 = CsphH5RowSpace(sid, n, 2, sim->nglobal);
  PetscCall(CsphH5WriteRows(file, "position", H5T_NATIVE_DOUBLE, fs2, pos, n, 2));
  PetscCall(CsphH5WriteRows(file, "velocity", H5T_NATIVE_DOUBLE, fs2, vel, n, 2));
  {
    static const char *names[] = {"density", "pressure", "internal_energy", "mass", "h"};
    for (int k = 0; k < 5; k++) PetscCall(CsphH5WriteRows(file, names[k], H5T_NATIVE_DOUBLE, fs1, sc[k], n, 1));
  }
  PetscCall(CsphH5WriteRows(file, "material", H5T_NATIVE_INT, fs1, mat, n, 1));
  PetscCall(CsphH5WriteRows(file, "rank", H5T_NATIVE_INT, fs1, rank, n, 1));
  PetscCall(CsphH5WriteRows(file, "id", H5T_NATIVE_LLONG, fs1, id, n, 1));
  H5Sclose(fs1); H5Sclose(fs2);
  PetscCall(CsphH5Commit(sim->comm, file, path));
  PetscCall(PetscFree2(perm, sid));
  PetscCall(PetscFree3(mat, rank, id));
  for (int k = 0; k < 5; k++) PetscCall(PetscFree(sc[k]));
  PetscCall(PetscFree2(pos, vel));
  if (sim->snap >= sim->snap_cap) {
    PetscReal *nt;
    sim->snap_cap = 2 * sim->snap_cap + 16;
    PetscCall(PetscMalloc1(sim->snap_cap, &nt));
    if (sim->snap) PetscCall(PetscArraycpy(nt, sim->snap_times, sim->snap));
    PetscCall(PetscFree(sim->snap_times));
    sim->snap_times = nt;
  }
  sim->snap_times[sim->snap++] = t;
  PetscCall(WriteXDMF(sim));
  PetscCall(PetscLogEventEnd(sim->ev_output, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOutputDiagnostics(CsphSim *sim, PetscReal t, PetscReal dt, PetscInt step)
{
  CsphTotals     tt;
  PetscReal     *st;
  PetscLogDouble now;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(CsphTotalsCompute(sim, st, &tt));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  if (step == 0) sim->tot0 = tt;
  sim->tot_last = tt;
  PetscCall(PetscTime(&now));
  if (sim->rank == 0 && sim->diag) {
    const CsphTotals *t0 = &sim->tot0;
    PetscReal         ps = PetscSqrtReal(2.0 * t0->mass * PetscAbsReal(t0->energy));
    if (ps == 0) ps = 1.0;
    fprintf(sim->diag, "%" PetscInt_FMT ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.6e,%.6e,%.6e,%.6e,%.3f\n", step, (double)t, (double)dt, (double)tt.mass, (double)tt.mom[0], (double)tt.mom[1], (double)tt.energy,
            (double)((tt.mass - t0->mass) / t0->mass), (double)((tt.mom[0] - t0->mom[0]) / ps), (double)((tt.mom[1] - t0->mom[1]) / ps), (double)(t0->energy != 0 ? (tt.energy - t0->energy) / PetscAbsReal(t0->energy) : tt.energy), now - sim->wall0);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CsphOutputFinish(CsphSim *sim, PetscReal t)
{
  PetscLogDouble now;
  char           path[PETSC_MAX_PATH_LEN + 32], tmp[PETSC_MAX_PATH_LEN + 48];

  PetscFunctionBegin;
  double         mem[2];
  PetscCall(PetscTime(&now));
  sim->wall = now - sim->wall0;
  {
    /* memory per particle: growth of the peak resident set since start-up, summed over ranks */
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    mem[0] = 1024.0 * (double)ru.ru_maxrss - sim->rss0;
    mem[1] = 1024.0 * (double)ru.ru_maxrss;
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, mem, 2, MPI_DOUBLE, MPI_SUM, sim->comm));
  }
  if (sim->rank) PetscFunctionReturn(0);
  if (sim->diag) { fclose(sim->diag); sim->diag = NULL; }
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/run.json", sim->outdir));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  {
    FILE           *f  = fopen(tmp, "w");
    const CsphTotals *a = &sim->tot0, *b = &sim->tot_last;
    PetscCheck(f, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write %s", tmp);
    fprintf(f, "{\n  \"status\": \"%s%s\",\n", sim->fail.set ? "failed: " : "finished", sim->fail.set ? sim->fail.what : "");
    fprintf(f, "  \"case\": \"%s\",\n  \"geometry\": \"%s\",\n  \"scheme\": \"%s\",\n  \"kernel\": \"%s\",\n  \"particles\": %d,\n  \"ranks\": %d,\n  \"steps\": %d,\n", sim->name, CsphGeometryNames[sim->geom], sim->pair.name, sim->kernel.name, (int)sim->nglobal, (int)sim->size, (int)sim->steps);
    fprintf(f, "  \"t_end\": %.17g,\n  \"wall_seconds\": %.6f,\n  \"snapshots\": %d,\n  \"energy_drift\": %.6e,\n  \"reference\": \"%s\",\n  \"xdmf\": \"%s.xmf\",\n", (double)t, (double)sim->wall, (int)sim->snap, (double)(a->energy != 0 ? (b->energy - a->energy) / PetscAbsReal(a->energy) : 0), sim->reference, sim->name);
    fprintf(f, "  \"balance\": \"%s\",\n  \"imbalance_initial\": %.4f,\n  \"imbalance_final\": %.4f,\n  \"imbalance_max\": %.4f,\n  \"repartitions\": %d,\n", CsphBalanceNames[sim->halo.balance], (double)sim->halo.imbalance0, (double)sim->halo.imbalance, (double)sim->halo.imbalance_max, (int)sim->halo.repartitions);
    fprintf(f, "  \"particle_steps_per_second_per_core\": %.6e,\n  \"peak_rss_bytes\": %.0f,\n  \"bytes_per_particle\": %.1f\n}\n", sim->wall > 0 ? (double)sim->nglobal * (sim->steps - sim->step0) / (sim->wall * sim->size) : 0.0, mem[1], mem[0] / (double)sim->nglobal);
    fclose(f);
  }
  PetscCheck(!rename(tmp, path), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot rename %s", tmp);
  PetscFunctionReturn(0);
}
