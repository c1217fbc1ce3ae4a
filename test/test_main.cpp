// Catch2 runner inside PetscInitialize/PetscFinalize (docs/petsc-notes.md).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <csph/sim.h>

int main(int argc, char **argv)
{
  int    pargc    = 1;
  char  *pargv0[] = {argv[0], nullptr};
  char **pargv    = pargv0;
  if (PetscInitialize(&pargc, &pargv, nullptr, nullptr)) return 1;
  CsphErrorHandlerPush(); // expected input errors print one line, not a traceback
  int result = Catch::Session().run(argc, argv);
  PetscFinalize();
  return result;
}
