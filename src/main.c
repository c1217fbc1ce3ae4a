/* csph: axisymmetric contact SPH. Usage: mpirun -n N csph -options_file cases/NAME.opts */
#include <csph/sim.h>
#include <string.h>
#include <unistd.h>

static const char help[] = "csph: contact SPH for axisymmetric (r-z), planar and 3-D Cartesian flows.\n"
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

/* One command for both builds: a geometry of the other dimension (cartesian3d in csph, planar or
   axisymmetric in csph3d) re-executes this process as its sibling binary from the same folder,
   before MPI starts, with the same arguments (every rank does the same, so mpirun sees one job). */
static void RunSibling(char **argv, const char *geom)
{
  const int other = CSPH_DIM == 2 ? !strcmp(geom, "cartesian3d")
                                  : (!strcmp(geom, "planar") || !strcmp(geom, "axisymmetric"));
  char      path[4096];
  ssize_t   n = readlink("/proc/self/exe", path, sizeof(path) - 16);
  if (!other || n <= 0) return;
  path[n]     = 0;
  char *slash = strrchr(path, '/');
  if (!slash) return;
  strcpy(slash + 1, CSPH_DIM == 2 ? "csph3d" : "csph");
  if (access(path, X_OK)) return; /* not built: the geometry option's error lists this build's choices */
  execv(path, argv);
}

int main(int argc, char **argv)
{
  PetscErrorCode ierr;
  int            code = 0;

  /* a missing or malformed options file is a user error: checked before PETSc reads it */
  {
    char        msg[512] = "", geom[64] = "";
    int         bad = CsphOptionsFilesCheck(argc, argv, msg, sizeof(msg), geom, sizeof(geom));
    PetscMPIInt rank;
    if (!bad) RunSibling(argv, geom);
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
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
