/* Private to src/io: collective HDF5 rows in particle-id order. */
#ifndef CSPH_IO_H5ROWS_H
#define CSPH_IO_H5ROWS_H
#include <petscsys.h>
#include <hdf5.h>
#include <csph/fields.h>

hid_t          CsphH5RowSpace(const PetscInt *sid, PetscInt n, PetscInt ncomp, PetscInt N);
PetscErrorCode CsphH5WriteRows(hid_t file, const char *name, hid_t type, hid_t fs, const void *buf, PetscInt n,
                               PetscInt ncomp);
void           CsphH5Attr(hid_t file, const char *name, hid_t type, const void *v);
PetscErrorCode CsphH5Create(MPI_Comm comm, const char *path, hid_t *file);
PetscErrorCode CsphH5Commit(MPI_Comm comm, hid_t file, const char *path);
/* HDF5 type of a field's file storage */
hid_t CsphH5NativeType(CsphH5Type t);
/* One field as an N x nc dataset (N x 1: a vector of N) from this rank's rows in sorted-id order */
PetscErrorCode CsphH5WriteField(hid_t file, const CsphField *fd, const PetscInt *sid, PetscInt n, PetscInt nc,
                                PetscInt N, const void *buf);
#endif
