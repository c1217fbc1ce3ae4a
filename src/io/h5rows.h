/* Private to src/io: collective HDF5 rows in particle-id order. */
#ifndef CSPH_IO_H5ROWS_H
#define CSPH_IO_H5ROWS_H
#include <petscsys.h>
#include <hdf5.h>

hid_t          CsphH5RowSpace(const PetscInt *sid, PetscInt n, PetscInt ncomp, PetscInt N);
PetscErrorCode CsphH5WriteRows(hid_t file, const char *name, hid_t type, hid_t fs, const void *buf, PetscInt n, PetscInt ncomp);
void           CsphH5Attr(hid_t file, const char *name, hid_t type, const void *v);
PetscErrorCode CsphH5Create(MPI_Comm comm, const char *path, hid_t *file);
PetscErrorCode CsphH5Commit(MPI_Comm comm, hid_t file, const char *path);
#endif
