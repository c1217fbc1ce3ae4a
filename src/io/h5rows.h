/* Private to src/io: collective HDF5 rows in particle-id order. */
#ifndef CSPH_IO_H5ROWS_H
#define CSPH_IO_H5ROWS_H
#include <petscsys.h>
#include <hdf5.h>
#include <csph/derive.h>

hid_t          CsphH5RowSpace(const PetscInt *sid, PetscInt n, PetscInt ncomp, PetscInt N);
PetscErrorCode CsphH5WriteRows(hid_t file, const char *name, hid_t type, hid_t fs, const void *buf, PetscInt n,
                               PetscInt ncomp);
void           CsphH5Attr(hid_t file, const char *name, hid_t type, const void *v);
PetscErrorCode CsphH5Create(MPI_Comm comm, const char *path, hid_t *file);
PetscErrorCode CsphH5Commit(MPI_Comm comm, hid_t file, const char *path);
/* HDF5 type of a field's file storage */
hid_t CsphH5NativeType(CsphH5Type t);
/* perm: the permutation that sorts the n local ids; sid: the sorted ids (free with PetscFree2) */
PetscErrorCode CsphSortIds(PetscInt n, const PetscInt *id, PetscInt **perm, PetscInt **sid);
/* Every field of the table with `flag`, as datasets of N rows in id order (rows: the state rows;
   v: the derived fields, NULL when no derived field has the flag) */
PetscErrorCode CsphH5WriteFields(hid_t file, unsigned flag, const CsphStateLayout *L, void *const sw[CSPH_NSWARMFIELDS],
                                 const PetscReal *rows, const CsphView *v, PetscMPIInt rank, PetscInt n,
                                 const PetscInt *perm, const PetscInt *sid, PetscInt N);
/* One field as an N x nc dataset (N x 1: a vector of N) from this rank's rows in sorted-id order */
PetscErrorCode CsphH5WriteField(hid_t file, const CsphField *fd, const PetscInt *sid, PetscInt n, PetscInt nc,
                                PetscInt N, const void *buf);
#endif
