#include <csph/particles.h>

PetscErrorCode CsphParticlesCreate(MPI_Comm comm, DM *sw)
{
  PetscFunctionBegin;
  PetscCall(DMCreate(comm, sw));
  PetscCall(DMSetType(*sw, DMSWARM));
  PetscCall(DMSetDimension(*sw, 2));
  PetscCall(DMSwarmSetType(*sw, DMSWARM_BASIC));
  PetscCall(DMSwarmInitializeFieldRegister(*sw));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, CSPH_FIELD_STATE, CSPH_NSTATE, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, CSPH_FIELD_MASS, 1, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, CSPH_FIELD_RHO0, 1, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, CSPH_FIELD_MAT, 1, PETSC_INT));
  PetscCall(DMSwarmRegisterPetscDatatypeField(*sw, CSPH_FIELD_ID, 1, PETSC_INT));
  PetscCall(DMSwarmFinalizeFieldRegister(*sw));
  PetscFunctionReturn(0);
}
