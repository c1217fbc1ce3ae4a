/* Collective HDF5 helpers: datasets whose rows are particles in id order. */
#include "h5rows.h"
#include <stdio.h>

/* File dataspace of N rows x ncomp with this rank's rows selected: the sorted ids sid[0..n)
   as contiguous runs (particles of one rank are mostly runs of consecutive ids, so the
   selection stays small, unlike a point selection). */
hid_t CsphH5RowSpace(const PetscInt *sid, PetscInt n, PetscInt ncomp, PetscInt N)
{
  hsize_t dims[2] = {(hsize_t)N, (hsize_t)ncomp};
  hid_t   fs      = H5Screate_simple(ncomp > 1 ? 2 : 1, dims, NULL);
  if (n == 0) {
    H5Sselect_none(fs);
    return fs;
  }
  for (PetscInt i = 0, first = 1; i < n;) {
    PetscInt j = i + 1;
    while (j < n && sid[j] == sid[j - 1] + 1) j++;
    hsize_t start[2] = {(hsize_t)sid[i], 0}, count[2] = {(hsize_t)(j - i), (hsize_t)ncomp};
    H5Sselect_hyperslab(fs, first ? H5S_SELECT_SET : H5S_SELECT_OR, start, NULL, count, NULL);
    first = 0;
    i     = j;
  }
  return fs;
}

/* One dataset, written collectively from a buffer in sorted-id order. */
PetscErrorCode CsphH5WriteRows(hid_t file, const char *name, hid_t type, hid_t fs, const void *buf, PetscInt n,
                               PetscInt ncomp)
{
  hsize_t cnt = (hsize_t)(n * ncomp);
  hid_t   ms, ds, xfer, sp;

  PetscFunctionBegin;
  sp = H5Scopy(fs);
  H5Sselect_all(sp);
  ds = H5Dcreate2(file, name, type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(sp);
  PetscCheck(ds >= 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "H5Dcreate2 %s failed", name);
  ms = H5Screate_simple(1, &cnt, NULL);
  if (n == 0) H5Sselect_none(ms);
  xfer = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE);
  PetscCheck(H5Dwrite(ds, type, ms, fs, xfer, buf) >= 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "H5Dwrite %s failed", name);
  H5Pclose(xfer);
  H5Sclose(ms);
  H5Dclose(ds);
  PetscFunctionReturn(0);
}

void CsphH5Attr(hid_t file, const char *name, hid_t type, const void *v)
{
  hid_t s = H5Screate(H5S_SCALAR), a = H5Acreate2(file, name, type, s, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, v);
  H5Aclose(a);
  H5Sclose(s);
}

/* Collective create of PATH.tmp; CsphH5Commit closes it and renames it to PATH, so a crash
   never leaves a half-written PATH. */
PetscErrorCode CsphH5Create(MPI_Comm comm, const char *path, hid_t *file)
{
  char  tmp[PETSC_MAX_PATH_LEN + 80];
  hid_t fapl;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  *file = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  PetscCheck(*file >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot create %s", tmp);
  PetscFunctionReturn(0);
}

PetscErrorCode CsphH5Commit(MPI_Comm comm, hid_t file, const char *path)
{
  char        tmp[PETSC_MAX_PATH_LEN + 80];
  PetscMPIInt rank;

  PetscFunctionBegin;
  H5Fclose(file);
  PetscCallMPI(MPI_Barrier(comm));
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", path));
  if (rank == 0) PetscCheck(!rename(tmp, path), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot rename %s", tmp);
  PetscFunctionReturn(0);
}

hid_t CsphH5NativeType(CsphH5Type t)
{
  return t == CSPH_H5_DOUBLE ? H5T_NATIVE_DOUBLE : (t == CSPH_H5_INT32 ? H5T_NATIVE_INT : H5T_NATIVE_LLONG);
}

PetscErrorCode CsphH5WriteField(hid_t file, const CsphField *fd, const PetscInt *sid, PetscInt n, PetscInt nc,
                                PetscInt N, const void *buf)
{
  hid_t fs = CsphH5RowSpace(sid, n, nc, N);

  PetscFunctionBegin;
  PetscCall(CsphH5WriteRows(file, fd->name, CsphH5NativeType(fd->h5), fs, buf, n, nc));
  H5Sclose(fs);
  PetscFunctionReturn(0);
}

/* Component c of field fd for local particle i (double) */
static PetscReal FieldValue(const CsphField *fd, const CsphStateLayout *L, void *const sw[CSPH_NSWARMFIELDS],
                            const PetscReal *rows, const CsphView *v, PetscMPIInt rank, PetscInt i, PetscInt c)
{
  const PetscInt nc = CsphFieldComponents(fd, L->bs);
  switch (fd->source) {
  case CSPH_AT_SWARM: {
    const PetscInt f = (PetscInt)(fd - CsphFields);
    if (f == CSPH_FLD_STATE) return rows[i * L->bs + c];
    return fd->type == PETSC_INT ? (PetscReal)((const PetscInt *)sw[f])[i * nc + c]
                                 : ((const PetscReal *)sw[f])[i * nc + c];
  }
  case CSPH_AT_STATE: return rows[i * L->bs + L->block[CsphStateBlockOf(L, fd)].offset + c];
  case CSPH_AT_VIEW: return (*(PetscReal *const *)((const char *)v + fd->where))[i];
  case CSPH_AT_RECORD: return *(const PetscReal *)((const char *)&v->rec[i] + fd->where);
  default: return (PetscReal)rank;
  }
}

PetscErrorCode CsphSortIds(PetscInt n, const PetscInt *id, PetscInt **perm, PetscInt **sid)
{
  PetscFunctionBegin;
  PetscCall(PetscMalloc2(n + 1, perm, n + 1, sid));
  for (PetscInt i = 0; i < n; i++) (*perm)[i] = i;
  PetscCall(PetscSortIntWithPermutation(n, id, *perm));
  for (PetscInt i = 0; i < n; i++) (*sid)[i] = id[(*perm)[i]];
  PetscFunctionReturn(0);
}

PetscErrorCode CsphH5WriteFields(hid_t file, unsigned flag, const CsphStateLayout *L, void *const sw[CSPH_NSWARMFIELDS],
                                 const PetscReal *rows, const CsphView *v, PetscMPIInt rank, PetscInt n,
                                 const PetscInt *perm, const PetscInt *sid, PetscInt N)
{
  void *buf;

  PetscFunctionBegin;
  PetscCall(PetscMalloc(sizeof(double) * (size_t)(n * L->bs + 1), &buf));
  for (PetscInt f = 0; f < CsphNFields; f++) {
    const CsphField *fd = &CsphFields[f];
    const PetscInt   nc = CsphFieldComponents(fd, L->bs);
    if (!(fd->flags & flag) || !CsphFieldPresent(L, fd)) continue;
    for (PetscInt q = 0; q < n; q++)
      for (PetscInt c = 0; c < nc; c++) {
        const PetscReal val = FieldValue(fd, L, sw, rows, v, rank, perm[q], c);
        if (fd->h5 == CSPH_H5_DOUBLE) ((double *)buf)[q * nc + c] = val;
        else if (fd->h5 == CSPH_H5_INT32) ((int *)buf)[q * nc + c] = (int)val;
        else ((long long *)buf)[q * nc + c] = (long long)val;
      }
    PetscCall(CsphH5WriteField(file, fd, sid, n, nc, N, buf));
  }
  PetscCall(PetscFree(buf));
  PetscFunctionReturn(0);
}
