/* csph: axisymmetric contact SPH. Usage: mpirun -n N csph -options_file cases/NAME.opts */
#include <csph/sim.h>

static const char help[] = "csph: contact SPH for axisymmetric (r-z) and planar flows.\n"
                           "Usage: mpirun -n N csph -options_file cases/NAME.opts [-csph_* options] [-ts_* options]\n";

static PetscErrorCode Main(void)
{
  CsphSim *sim = NULL;

  PetscFunctionBegin;
  PetscCall(CsphSimCreate(PETSC_COMM_WORLD, &sim));
  PetscCall(CsphSimSetFromOptions(sim));
  if (sim->help) { /* options listed; nothing to run */
    PetscCall(CsphSimDestroy(&sim));
    PetscFunctionReturn(0);
  }
  PetscCall(CsphSimSetUp(sim));
  PetscCall(CsphOutputPrepare(sim));
  PetscCall(PetscPrintf(sim->comm, "csph: case %s, %s, scheme %s, %" PetscInt_FMT " particles on %d ranks (load imbalance %.3f, %s), output in %s\n", sim->name, CsphGeometryNames[sim->geom], sim->pair.name, sim->nglobal, (int)sim->size, (double)sim->halo.imbalance, CsphBalanceNames[sim->halo.balance], sim->outdir));
  PetscCall(CsphSimRun(sim));
  PetscCall(PetscPrintf(sim->comm, "csph: done: %" PetscInt_FMT " steps, t = %g, wall %.2f s; ParaView file %s/%s.xmf\n", sim->steps, (double)sim->t_end, sim->wall, sim->outdir, sim->name));
  PetscCall(CsphSimDestroy(&sim));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscErrorCode ierr;

  ierr = PetscInitialize(&argc, &argv, NULL, help);
  if (ierr) return 1;
  ierr = CsphErrorHandlerPush();
  if (!ierr) ierr = Main();
  if (ierr) {
    /* user-input errors are collective: finalize cleanly and exit 2; anything else aborts */
    if (ierr == CSPH_ERR_INPUT) { PetscFinalize(); return 2; }
    if (ierr == CSPH_ERR_FAIL) { PetscFinalize(); return 3; } /* failed run, reported and saved */
    MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
  return PetscFinalize() ? 1 : 0;
}
