/* Checkpoint and restart: the full state (TS state block, constants, ids) in id order plus
   where the time loop stands (t, next dt, step, next output and checkpoint times, snapshot
   list, initial totals). Written collectively under a temporary name and renamed, so a crash
   never leaves a broken checkpoint. A restart reads contiguous id blocks per rank; the first
   decomposition moves particles to their owners. Because the pair loop does not depend on the
   particle order or the rank count, a restart continues bit-identically. */
#include <csph/sim.h>
#include "h5rows.h"
#include <stdio.h>

PetscErrorCode CsphCheckpointWrite(CsphSim *sim, const char *name)
{
  PetscInt   n, *perm, *sid, *mat, *id;
  PetscReal *st, *mass, *rho0, *bst, *bm, *br;
  int       *bmat;
  long long *bid, step = sim->loop.step, snap = sim->snap, N = sim->nglobal;
  char       path[PETSC_MAX_PATH_LEN + 64];
  hid_t      file, fs1, fs6;
  double     tot[4] = {sim->tot0.mass, sim->tot0.mom[0], sim->tot0.mom[1], sim->tot0.energy};

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(sim->ev_output, 0, 0, 0, 0));
  PetscCall(DMSwarmGetLocalSize(sim->sw, &n));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MAT, NULL, NULL, (void **)&mat));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
  PetscCall(PetscMalloc2(n + 1, &perm, n + 1, &sid));
  PetscCall(PetscMalloc5(CSPH_NSTATE * n + 1, &bst, n + 1, &bm, n + 1, &br, n + 1, &bmat, n + 1, &bid));
  for (PetscInt i = 0; i < n; i++) perm[i] = i;
  PetscCall(PetscSortIntWithPermutation(n, id, perm));
  for (PetscInt k = 0; k < n; k++) {
    const PetscInt i = perm[k];
    for (int c = 0; c < CSPH_NSTATE; c++) bst[CSPH_NSTATE * k + c] = st[CSPH_NSTATE * i + c];
    bm[k] = mass[i]; br[k] = rho0[i]; bmat[k] = (int)mat[i]; bid[k] = id[i]; sid[k] = id[i];
  }
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MAT, NULL, NULL, (void **)&mat));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));

  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/%s", sim->outdir, name));
  PetscCall(CsphH5Create(sim->comm, path, &file));
  CsphH5Attr(file, "time", H5T_NATIVE_DOUBLE, &sim->loop.t);
  CsphH5Attr(file, "dt_next", H5T_NATIVE_DOUBLE, &sim->loop.dt_next);
  CsphH5Attr(file, "t_out", H5T_NATIVE_DOUBLE, &sim->loop.t_out);
  CsphH5Attr(file, "t_checkpoint", H5T_NATIVE_DOUBLE, &sim->loop.t_ck);
  CsphH5Attr(file, "step", H5T_NATIVE_LLONG, &step);
  CsphH5Attr(file, "snapshots", H5T_NATIVE_LLONG, &snap);
  CsphH5Attr(file, "particles", H5T_NATIVE_LLONG, &N);
  {
    long long ef = sim->energy;
    CsphH5Attr(file, "energy_form", H5T_NATIVE_LLONG, &ef); /* what the state's energy slot holds */
  }
  {
    hsize_t d4 = 4, ds = (hsize_t)PetscMax(sim->snap, 1);
    hid_t   s4 = H5Screate_simple(1, &d4, NULL), a4 = H5Acreate2(file, "totals0", H5T_NATIVE_DOUBLE, s4, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a4, H5T_NATIVE_DOUBLE, tot);
    H5Aclose(a4); H5Sclose(s4);
    hid_t ss = H5Screate_simple(1, &ds, NULL), as = H5Acreate2(file, "snapshot_times", H5T_NATIVE_DOUBLE, ss, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(as, H5T_NATIVE_DOUBLE, sim->snap_times);
    H5Aclose(as); H5Sclose(ss);
  }
  fs1 = CsphH5RowSpace(sid, n, 1, sim->nglobal);
  fs6 = CsphH5RowSpace(sid, n, CSPH_NSTATE, sim->nglobal);
  PetscCall(CsphH5WriteRows(file, "state", H5T_NATIVE_DOUBLE, fs6, bst, n, CSPH_NSTATE));
  PetscCall(CsphH5WriteRows(file, "mass", H5T_NATIVE_DOUBLE, fs1, bm, n, 1));
  PetscCall(CsphH5WriteRows(file, "rho0", H5T_NATIVE_DOUBLE, fs1, br, n, 1));
  PetscCall(CsphH5WriteRows(file, "material", H5T_NATIVE_INT, fs1, bmat, n, 1));
  PetscCall(CsphH5WriteRows(file, "id", H5T_NATIVE_LLONG, fs1, bid, n, 1));
  H5Sclose(fs1); H5Sclose(fs6);
  PetscCall(CsphH5Commit(sim->comm, file, path));
  PetscCall(PetscFree5(bst, bm, br, bmat, bid));
  PetscCall(PetscFree2(perm, sid));
  PetscCall(PetscLogEventEnd(sim->ev_output, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

static PetscErrorCode ReadBlock(hid_t file, const char *name, hid_t type, PetscInt first, PetscInt n, PetscInt ncomp, void *buf)
{
  hid_t   ds = H5Dopen2(file, name, H5P_DEFAULT), fs, ms;
  hsize_t start[2] = {(hsize_t)first, 0}, count[2] = {(hsize_t)n, (hsize_t)ncomp}, cnt = (hsize_t)(n * ncomp);

  PetscFunctionBegin;
  PetscCheck(ds >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "checkpoint has no dataset %s", name);
  fs = H5Dget_space(ds);
  if (n > 0) H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL);
  else H5Sselect_none(fs);
  ms = H5Screate_simple(1, &cnt, NULL);
  if (n == 0) H5Sselect_none(ms);
  PetscCheck(H5Dread(ds, type, ms, fs, H5P_DEFAULT, buf) >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "cannot read %s", name);
  H5Sclose(ms); H5Sclose(fs); H5Dclose(ds);
  PetscFunctionReturn(0);
}

static void ReadAttr(hid_t file, const char *name, hid_t type, void *v)
{
  hid_t a = H5Aopen(file, name, H5P_DEFAULT);
  H5Aread(a, type, v);
  H5Aclose(a);
}

/* Fills the (empty) swarm from -csph_restart and sets the loop state. */
PetscErrorCode CsphCheckpointRead(CsphSim *sim)
{
  hid_t      fapl, file;
  long long  N, step, snap;
  PetscInt   first, last, n;
  PetscReal *st, *mass, *rho0;
  PetscInt  *mat, *id;
  int       *bmat;
  long long *bid;
  double     tot[4];
  int        ok;

  PetscFunctionBegin;
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, sim->comm, MPI_INFO_NULL);
  file = H5Fopen(sim->restart, H5F_ACC_RDONLY, fapl);
  H5Pclose(fapl);
  ok = file >= 0 && H5Aexists(file, "particles") > 0;
  if (!ok) CsphInputError(sim->comm, "-csph_restart: '%s' is not a csph checkpoint", sim->restart);
  ReadAttr(file, "particles", H5T_NATIVE_LLONG, &N);
  ReadAttr(file, "step", H5T_NATIVE_LLONG, &step);
  ReadAttr(file, "snapshots", H5T_NATIVE_LLONG, &snap);
  ReadAttr(file, "time", H5T_NATIVE_DOUBLE, &sim->loop.t);
  ReadAttr(file, "dt_next", H5T_NATIVE_DOUBLE, &sim->loop.dt_next);
  ReadAttr(file, "t_out", H5T_NATIVE_DOUBLE, &sim->loop.t_out);
  ReadAttr(file, "t_checkpoint", H5T_NATIVE_DOUBLE, &sim->loop.t_ck);
  ReadAttr(file, "totals0", H5T_NATIVE_DOUBLE, tot);
  {
    long long ef = CSPH_ENERGY_TOTAL;
    if (H5Aexists(file, "energy_form") > 0) ReadAttr(file, "energy_form", H5T_NATIVE_LLONG, &ef);
    if (ef != sim->energy) CsphInputError(sim->comm, "-csph_restart: '%s' holds the %s energy, the options ask for -csph_energy %s", sim->restart, CsphEnergyNames[ef], CsphEnergyNames[sim->energy]);
  }
  sim->loop.step = (PetscInt)step;
  sim->steps     = (PetscInt)step;
  sim->nglobal   = (PetscInt)N;
  sim->tot0.mass = tot[0]; sim->tot0.mom[0] = tot[1]; sim->tot0.mom[1] = tot[2]; sim->tot0.energy = tot[3];
  sim->snap_cap  = (PetscInt)snap + 16;
  PetscCall(PetscFree(sim->snap_times));
  PetscCall(PetscMalloc1(sim->snap_cap, &sim->snap_times));
  ReadAttr(file, "snapshot_times", H5T_NATIVE_DOUBLE, sim->snap_times);
  sim->snap = (PetscInt)snap;

  first = (PetscInt)((N * (PetscInt64)sim->rank) / sim->size);
  last  = (PetscInt)((N * (PetscInt64)(sim->rank + 1)) / sim->size);
  n     = last - first;
  PetscCall(DMSwarmSetLocalSizes(sim->sw, n, 16));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_MAT, NULL, NULL, (void **)&mat));
  PetscCall(DMSwarmGetField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
  PetscCall(ReadBlock(file, "state", H5T_NATIVE_DOUBLE, first, n, CSPH_NSTATE, st));
  PetscCall(ReadBlock(file, "mass", H5T_NATIVE_DOUBLE, first, n, 1, mass));
  PetscCall(ReadBlock(file, "rho0", H5T_NATIVE_DOUBLE, first, n, 1, rho0));
  PetscCall(PetscMalloc2(n + 1, &bmat, n + 1, &bid));
  PetscCall(ReadBlock(file, "material", H5T_NATIVE_INT, first, n, 1, bmat));
  PetscCall(ReadBlock(file, "id", H5T_NATIVE_LLONG, first, n, 1, bid));
  for (PetscInt i = 0; i < n; i++) {
    mat[i] = bmat[i];
    id[i]  = (PetscInt)bid[i];
    if (mat[i] < 0 || mat[i] >= sim->scene.nmat) ok = 0;
  }
  PetscCall(PetscFree2(bmat, bid));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_ID, NULL, NULL, (void **)&id));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MAT, NULL, NULL, (void **)&mat));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_RHO0, NULL, NULL, (void **)&rho0));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_MASS, NULL, NULL, (void **)&mass));
  PetscCall(DMSwarmRestoreField(sim->sw, CSPH_FIELD_STATE, NULL, NULL, (void **)&st));
  H5Fclose(file);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &ok, 1, MPI_INT, MPI_MIN, sim->comm));
  if (!ok) CsphInputError(sim->comm, "-csph_restart: '%s' uses more materials than -csph_materials declares", sim->restart);
  sim->restarted = PETSC_TRUE;
  PetscFunctionReturn(0);
}
