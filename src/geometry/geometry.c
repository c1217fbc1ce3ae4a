/* Registry of geometries (include/csph/geometry.h). */
#include <csph/geometry.h>
#include <csph/options.h>

PetscFunctionList CsphGeometryList = NULL;

PetscErrorCode CsphGeometryRegisterAll(void)
{
  PetscFunctionBegin;
  if (CsphGeometryList) PetscFunctionReturn(0);
#if CSPH_DIM == 2
  PetscCall(CsphRegister(&CsphGeometryList, "planar", CsphGeometryGet_Cartesian));
  PetscCall(CsphRegister(&CsphGeometryList, "axisymmetric", CsphGeometryGet_Axisymmetric));
#else
  PetscCall(CsphRegister(&CsphGeometryList, "cartesian3d", CsphGeometryGet_Cartesian));
#endif
  PetscFunctionReturn(0);
}

PetscErrorCode CsphGeometryFromName(MPI_Comm comm, const char *name, const CsphGeometry **g)
{
  PetscFunctionBegin;
  PetscCall(CsphGeometryRegisterAll());
  PetscCall(CsphRegistryCreate(comm, CsphGeometryList, "-csph_geometry", name, g));
  PetscFunctionReturn(0);
}
