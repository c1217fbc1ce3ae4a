/* csph: axisymmetric contact SPH. Usage: mpirun -n N csph -options_file cases/NAME.opts */
#include <csph/sim.h>

static const char help[] = "csph: contact SPH for axisymmetric (r-z) and planar flows.\n"
                           "Usage: mpirun -n N csph -options_file cases/NAME.opts [-csph_* options] [-ts_* options]\n";

static PetscErrorCode Main(int *code)
{
  CsphSim  *sim = NULL;
  PetscBool failed;

  PetscFunctionBegin;
  PetscCall(CsphSimCreate(PETSC_COMM_WORLD, &sim));
  PetscCall(CsphSimSetFromOptions(sim));
  if (!sim->help) { /* with -help the options are listed; nothing to run */
    PetscCall(CsphSimSetUp(sim));
    PetscCall(PetscPrintf(sim->comm,
                          "csph: case %s, %s, scheme %s, %" PetscInt_FMT
                          " particles on %d ranks (load imbalance %.3f, %s), output in %s\n",
                          sim->out.name, sim->ph.geom->name, sim->ph.pair->name, sim->P.nglobal, (int)sim->size,
                          (double)sim->part.imbalance, CsphBalanceNames[sim->part.balance], sim->out.outdir));
    PetscCall(CsphSimRun(sim, &failed));
    if (failed) *code = 3; /* a failed run: reported and saved */
    else
      PetscCall(PetscPrintf(sim->comm,
                            "csph: done: %" PetscInt_FMT " steps, t = %g, wall %.2f s; ParaView file %s/%s.xmf\n",
                            sim->ti.loop.step, (double)sim->ti.loop.t, sim->ti.wall, sim->out.outdir, sim->out.name));
  }
  PetscCall(CsphSimDestroy(&sim));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscErrorCode ierr;
  int            code = 0;

  /* a missing or malformed options file is a user error: checked before PETSc reads it */
  {
    char        msg[512] = "";
    int         bad      = 0;
    PetscMPIInt rank;
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank == 0) bad = CsphOptionsFilesCheck(argc, argv, msg, sizeof(msg));
    MPI_Bcast(&bad, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (bad) {
      if (rank == 0) fprintf(stderr, "csph: error: %s\n", msg);
      MPI_Finalize();
      return 2;
    }
  }
  ierr = PetscInitialize(&argc, &argv, NULL, help);
  if (ierr) return 1;
  ierr = CsphErrorHandlerPush();
  if (!ierr) ierr = Main(&code);
  if (ierr) {
    /* user-input errors are collective: finalize cleanly and exit 2; anything else aborts */
    if (ierr == CSPH_ERR_INPUT) {
      PetscFinalize();
      MPI_Finalize();
      return 2;
    }
    MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
  ierr = PetscFinalize();
  MPI_Finalize(); /* MPI was initialised here, before PETSc */
  return ierr ? 1 : code;
}
