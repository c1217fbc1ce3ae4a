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
