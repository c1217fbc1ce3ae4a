// Kernel normalisation and derivative (continuum properties, by quadrature).
#include <catch2/catch.hpp>
#include <csph/kernel.h>
#include <cmath>

static void Quadrature(const CsphKernel &k, double h, double &norm, double &grad)
{
  // integral of W over the plane (must be 1) and of x dW/dx (must be -1: the SPH gradient of
  // a linear field is exact in the continuum). Midpoint rule on a fine grid.
  const int    n = 800;
  const double L = 2.0 * h * 1.0001, d = 2 * L / n;
  norm = grad = 0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      double x = -L + (i + 0.5) * d, y = -L + (j + 0.5) * d, r = std::hypot(x, y), q = r / h;
      norm += CsphKernelW(&k, q, h) * d * d;
      if (r > 0) grad += x * (CsphKerneldW(&k, q, h) / h) * (x / r) * d * d;
    }
}

TEST_CASE("kernels are normalised and their gradient is consistent", "[kernel]")
{
  for (const char *name : {"cubic", "wendland2"}) {
    CsphKernel k;
    REQUIRE(CsphKernelFromName(PETSC_COMM_WORLD, name, &k) == 0);
    for (double h : {0.5, 1.3}) {
      double norm, grad;
      Quadrature(k, h, norm, grad);
      INFO(name << " h=" << h);
      // midpoint quadrature with 800^2 points: error O(d^2) ~ 1e-5 (measured 2e-6)
      CHECK(norm == Approx(1.0).epsilon(2e-5));
      CHECK(grad == Approx(-1.0).epsilon(2e-5));
    }
  }
}

TEST_CASE("kernel derivative matches finite differences and vanishes at the support", "[kernel]")
{
  for (const char *name : {"cubic", "wendland2"}) {
    CsphKernel k;
    CsphKernelFromName(PETSC_COMM_WORLD, name, &k);
    for (double q = 0.05; q < 2.0; q += 0.05) {
      const double e  = 1e-6;
      const double fd = (CsphKernelW(&k, q + e, 1.0) - CsphKernelW(&k, q - e, 1.0)) / (2 * e);
      INFO(name << " q=" << q);
      CHECK(CsphKerneldW(&k, q, 1.0) == Approx(fd).margin(1e-8));
      CHECK(CsphKerneldW(&k, q, 1.0) <= 0.0);
    }
    CHECK(CsphKernelW(&k, 2.0, 1.0) == 0.0);
    CHECK(CsphKerneldW(&k, 2.0, 1.0) == 0.0);
  }
  CsphKernel k;
  CHECK(CsphKernelFromName(PETSC_COMM_WORLD, "gaussian", &k) == PETSC_ERR_USER_INPUT);
}
