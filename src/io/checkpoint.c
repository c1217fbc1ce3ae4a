/* Checkpoint and restart: every CSPH_FIELD_F_CHECKPOINT field of the table in id order, where
   the time loop stands (t, next dt, step, next output and checkpoint times, snapshot list,
   initial totals), and what the state is (dimension, block size, energy form) and which case it
   belongs to (case name and a fingerprint of the scene options). Written collectively under a
   temporary name and renamed, so a crash never leaves a broken checkpoint. A restart reads
   contiguous id blocks per rank; the first decomposition moves particles to their owners.
   Because the pair loop does not depend on the particle order or the rank count, a restart
   continues bit-identically. */
#define _POSIX_C_SOURCE 200809L /* fileno, strtok_r, fsync */
#include <csph/output.h>
#include <csph/options.h>
#include "h5rows.h"
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void AttrString(hid_t file, const char *name, const char *v)
{
  hid_t t = H5Tcopy(H5T_C_S1), s = H5Screate(H5S_SCALAR), a;
  H5Tset_size(t, strlen(v) + 1);
  a = H5Acreate2(file, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, t, v);
  H5Aclose(a);
  H5Sclose(s);
  H5Tclose(t);
}

static void ReadAttrString(hid_t file, const char *name, char *v, size_t len)
{
  v[0] = 0;
  if (H5Aexists(file, name) <= 0) return;
  hid_t a = H5Aopen(file, name, H5P_DEFAULT), t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, len);
  H5Aread(a, t, v);
  v[len - 1] = 0;
  H5Tclose(t);
  H5Aclose(a);
}

PetscErrorCode CsphCheckpointWrite(CsphOutput *o, CsphParticles *P, const CsphLoop *loop)
{
  const CsphStateLayout *L = &P->layout;
  PetscInt               n, *perm, *sid;
  void                  *sw[CSPH_NSWARMFIELDS];
  long long              step = loop->step, snap = o->snap, N = P->nglobal, ef = L->energy, bs = L->bs, dim = CSPH_DIM;
  char                   path[PETSC_MAX_PATH_LEN + 64];
  hid_t                  file;
  double                 tot[CSPH_DIM + 2];

  PetscFunctionBegin;
  PetscCall(PetscLogEventBegin(o->ev, 0, 0, 0, 0));
  /* the diagnostics up to this state are on disk before the checkpoint that continues them */
  if (o->rank == 0 && o->diag) {
    fflush(o->diag);
    fsync(fileno(o->diag));
  }
  tot[0] = o->tot0.mass;
  for (int d = 0; d < CSPH_DIM; d++) tot[1 + d] = o->tot0.mom[d];
  tot[CSPH_DIM + 1] = o->tot0.energy;
  PetscCall(DMSwarmGetLocalSize(P->sw, &n));
  PetscCall(CsphParticlesGetFields(P, sw));
  PetscCall(CsphSortIds(n, (const PetscInt *)sw[CSPH_FLD_ID], &perm, &sid));
  PetscCall(PetscSNPrintf(path, sizeof(path), "%s/checkpoint.h5", o->outdir));
  PetscCall(CsphH5Create(o->comm, path, &file));
  CsphH5Attr(file, "time", H5T_NATIVE_DOUBLE, &loop->t);
  CsphH5Attr(file, "dt_next", H5T_NATIVE_DOUBLE, &loop->dt_next);
  CsphH5Attr(file, "t_out", H5T_NATIVE_DOUBLE, &loop->t_out);
  CsphH5Attr(file, "t_checkpoint", H5T_NATIVE_DOUBLE, &loop->t_ck);
  CsphH5Attr(file, "step", H5T_NATIVE_LLONG, &step);
  CsphH5Attr(file, "snapshots", H5T_NATIVE_LLONG, &snap);
  CsphH5Attr(file, "particles", H5T_NATIVE_LLONG, &N);
  CsphH5Attr(file, "energy_form", H5T_NATIVE_LLONG, &ef); /* what the state's energy slot holds */
  CsphH5Attr(file, "state_block_size", H5T_NATIVE_LLONG, &bs);
  CsphH5Attr(file, "dimension", H5T_NATIVE_LLONG, &dim);
  AttrString(file, "case", o->name);
  AttrString(file, "fingerprint", o->fingerprint);
  {
    hsize_t d4 = CSPH_DIM + 2, ds = (hsize_t)PetscMax(o->snap, 1);
    hid_t   s4 = H5Screate_simple(1, &d4, NULL),
          a4   = H5Acreate2(file, "totals0", H5T_NATIVE_DOUBLE, s4, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a4, H5T_NATIVE_DOUBLE, tot);
    H5Aclose(a4);
    H5Sclose(s4);
    hid_t ss = H5Screate_simple(1, &ds, NULL),
          as = H5Acreate2(file, "snapshot_times", H5T_NATIVE_DOUBLE, ss, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(as, H5T_NATIVE_DOUBLE, o->snap_times);
    H5Aclose(as);
    H5Sclose(ss);
  }
  PetscCall(CsphH5WriteFields(file, CSPH_FIELD_F_CHECKPOINT, L, sw, (const PetscReal *)sw[CSPH_FLD_STATE], NULL,
                              o->rank, n, perm, sid, P->nglobal));
  PetscCall(CsphH5Commit(o->comm, file, path));
  PetscCall(PetscFree2(perm, sid));
  PetscCall(CsphParticlesRestoreFields(P, sw));
  PetscCall(PetscLogEventEnd(o->ev, 0, 0, 0, 0));
  PetscFunctionReturn(0);
}

static PetscErrorCode ReadBlock(hid_t file, const char *name, hid_t type, PetscInt first, PetscInt n, PetscInt ncomp,
                                void *buf, PetscBool *ok)
{
  hid_t   ds, fs, ms;
  hsize_t start[2] = {(hsize_t)first, 0}, count[2] = {(hsize_t)n, (hsize_t)ncomp}, cnt = (hsize_t)(n * ncomp),
          dims[2] = {0, 0};

  PetscFunctionBegin;
  *ok = PETSC_FALSE;
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) PetscFunctionReturn(0);
  ds = H5Dopen2(file, name, H5P_DEFAULT);
  fs = H5Dget_space(ds);
  H5Sget_simple_extent_dims(fs, dims, NULL);
  if (H5Sget_simple_extent_ndims(fs) == (ncomp > 1 ? 2 : 1) && (ncomp == 1 || dims[1] == (hsize_t)ncomp)) {
    if (n > 0) H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL);
    else H5Sselect_none(fs);
    ms = H5Screate_simple(1, &cnt, NULL);
    if (n == 0) H5Sselect_none(ms);
    *ok = (PetscBool)(H5Dread(ds, type, ms, fs, H5P_DEFAULT, buf) >= 0);
    H5Sclose(ms);
  }
  H5Sclose(fs);
  H5Dclose(ds);
  PetscFunctionReturn(0);
}

static void ReadAttr(hid_t file, const char *name, hid_t type, void *v)
{
  if (H5Aexists(file, name) <= 0) return;
  hid_t a = H5Aopen(file, name, H5P_DEFAULT);
  H5Aread(a, type, v);
  H5Aclose(a);
}

/* Rank 0 looks at the file before MPI-IO opens it: a directory or a non-HDF5 file would make the
   MPI-IO layer print pages of errors. */
static PetscErrorCode CheckFile(const CsphOutput *o)
{
  int ok = 0;

  PetscFunctionBegin;
  if (o->rank == 0) {
    struct stat   sb;
    unsigned char sig[8];
    FILE         *f;
    if (!stat(o->restart, &sb) && S_ISREG(sb.st_mode) && (f = fopen(o->restart, "rb"))) {
      ok = fread(sig, 1, 8, f) == 8 && !memcmp(sig, "\211HDF\r\n\032\n", 8);
      fclose(f);
    }
  }
  PetscCallMPI(MPI_Bcast(&ok, 1, MPI_INT, 0, o->comm));
  if (!ok) CsphInputError(o->comm, "-csph_restart: '%s' is not a readable csph checkpoint", o->restart);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphCheckpointRead(CsphOutput *o, CsphParticles *P, PetscInt nmat, CsphLoop *loop)
{
  const CsphStateLayout *L = &P->layout;
  hid_t                  fapl, file;
  long long              N = -1, step = 0, snap = 0, ef = -1, bs = -1, dim = -1;
  PetscInt               first, last, n;
  void                  *sw[CSPH_NSWARMFIELDS], *buf;
  double                 tot[CSPH_DIM + 2] = {0};
  char                   cname[PETSC_MAX_PATH_LEN], fp[sizeof(o->fingerprint)];
  int                    ok, readok = 1;

  PetscFunctionBegin;
  PetscCall(CheckFile(o));
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, o->comm, MPI_INFO_NULL);
  file = H5Fopen(o->restart, H5F_ACC_RDONLY, fapl);
  H5Pclose(fapl);
  ok = file >= 0 && H5Aexists(file, "particles") > 0;
  if (!ok) CsphInputError(o->comm, "-csph_restart: '%s' is not a csph checkpoint", o->restart);
  ReadAttr(file, "particles", H5T_NATIVE_LLONG, &N);
  ReadAttr(file, "step", H5T_NATIVE_LLONG, &step);
  ReadAttr(file, "snapshots", H5T_NATIVE_LLONG, &snap);
  ReadAttr(file, "time", H5T_NATIVE_DOUBLE, &loop->t);
  ReadAttr(file, "dt_next", H5T_NATIVE_DOUBLE, &loop->dt_next);
  ReadAttr(file, "t_out", H5T_NATIVE_DOUBLE, &loop->t_out);
  ReadAttr(file, "t_checkpoint", H5T_NATIVE_DOUBLE, &loop->t_ck);
  ReadAttr(file, "totals0", H5T_NATIVE_DOUBLE, tot);
  ReadAttr(file, "energy_form", H5T_NATIVE_LLONG, &ef);
  ReadAttr(file, "state_block_size", H5T_NATIVE_LLONG, &bs);
  ReadAttr(file, "dimension", H5T_NATIVE_LLONG, &dim);
  ReadAttrString(file, "case", cname, sizeof(cname));
  ReadAttrString(file, "fingerprint", fp, sizeof(fp));
  if (strcmp(cname, o->name) || strcmp(fp, o->fingerprint)) {
    H5Fclose(file);
    CsphInputError(o->comm,
                   "-csph_restart: '%s' is a checkpoint of case '%s' with another scene (fingerprint %s); these "
                   "options make case '%s' (fingerprint %s)",
                   o->restart, cname, fp[0] ? fp : "none", o->name, o->fingerprint);
  }
  if (ef != L->energy || bs != L->bs || dim != CSPH_DIM || N <= 0) {
    H5Fclose(file);
    CsphInputError(o->comm,
                   "-csph_restart: '%s' holds a %lld-D state of %lld entries (energy form %s); the options ask for a "
                   "%d-D state of %d (-csph_energy %s)",
                   o->restart, dim, bs, ef >= 0 && ef <= 1 ? CsphEnergyNames[ef] : "?", CSPH_DIM, (int)L->bs,
                   CsphEnergyNames[L->energy]);
  }
  loop->step   = (PetscInt)step;
  P->nglobal   = (PetscInt)N;
  o->tot0.mass = tot[0];
  for (int d = 0; d < CSPH_DIM; d++) o->tot0.mom[d] = tot[1 + d];
  o->tot0.energy = tot[CSPH_DIM + 1];
  o->snap_cap    = (PetscInt)snap + 16;
  PetscCall(PetscFree(o->snap_times));
  PetscCall(PetscCalloc1(o->snap_cap, &o->snap_times));
  ReadAttr(file, "snapshot_times", H5T_NATIVE_DOUBLE, o->snap_times);
  o->snap = (PetscInt)snap;

  first = (PetscInt)((N * (PetscInt64)o->rank) / o->nranks);
  last  = (PetscInt)((N * (PetscInt64)(o->rank + 1)) / o->nranks);
  n     = last - first;
  PetscCall(DMSwarmSetLocalSizes(P->sw, n, 16));
  PetscCall(CsphParticlesGetFields(P, sw));
  PetscCall(PetscMalloc(sizeof(double) * (size_t)(n * L->bs + 1), &buf));
  for (PetscInt f = 0; f < CSPH_NSWARMFIELDS && readok; f++) {
    const CsphField *fd = &CsphFields[f];
    const PetscInt   nc = CsphFieldComponents(fd, L->bs);
    PetscBool        got;
    if (!(fd->flags & CSPH_FIELD_F_CHECKPOINT)) continue;
    PetscCall(ReadBlock(file, fd->name, CsphH5NativeType(fd->h5), first, n, nc, buf, &got));
    readok = got;
    for (PetscInt q = 0; q < n * nc && got; q++) {
      if (fd->type == PETSC_REAL) ((PetscReal *)sw[f])[q] = ((double *)buf)[q];
      else
        ((PetscInt *)sw[f])[q] = fd->h5 == CSPH_H5_INT32 ? (PetscInt)((int *)buf)[q] : (PetscInt)((long long *)buf)[q];
    }
  }
  for (PetscInt i = 0; i < n && readok; i++)
    if (((PetscInt *)sw[CSPH_FLD_MATERIAL])[i] < 0 || ((PetscInt *)sw[CSPH_FLD_MATERIAL])[i] >= nmat) ok = 0;
  PetscCall(PetscFree(buf));
  PetscCall(CsphParticlesRestoreFields(P, sw));
  H5Fclose(file);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &readok, 1, MPI_INT, MPI_MIN, o->comm));
  if (!readok) CsphInputError(o->comm, "-csph_restart: '%s' lacks a field or has the wrong shape", o->restart);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &ok, 1, MPI_INT, MPI_MIN, o->comm));
  if (!ok) CsphInputError(o->comm, "-csph_restart: '%s' uses more materials than -csph_materials declares", o->restart);
  PetscFunctionReturn(0);
}
