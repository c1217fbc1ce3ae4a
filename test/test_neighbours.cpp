// The pair search against brute force: every pair within the kernel support (owned, halo,
// periodic images, mirror ghosts of walls and the axis, corners) is visited exactly once, on
// any number of ranks.
#include "helpers.hpp"
#include <algorithm>
#include <cmath>
#include <utility>

namespace {
struct Image {
  double    x[CSPH_DIM], h;
  long long key;
};
typedef std::vector<std::pair<long long, long long>> Pairs; // (owned id, neighbour key)

void Visitor(const CsphPart *a, const CsphPart *b, void *ctx)
{
  auto          *c   = (std::pair<Pairs *, CsphSim *> *)ctx;
  const CsphRHS &rhs = c->second->rhs;
  const PetscInt n   = rhs.rec.nown;
  if (a->src < n) c->first->push_back({rhs.k.id[a->src], rhs.rec.key[b->src]});
  if (b->src < n) c->first->push_back({rhs.k.id[b->src], rhs.rec.key[a->src]});
}

// Every particle of every rank, its periodic images and the mirror ghosts of those within reach
std::vector<Image> AllImages(CsphSim *sim)
{
  const CsphDomain   &dom = sim->dom;
  const PetscInt      n   = NOwn(sim);
  std::vector<double> mine;
  for (PetscInt i = 0; i < n; i++) {
    const CsphPart &p = Rec(sim, i);
    for (int d = 0; d < CSPH_DIM; d++) mine.push_back(p.x[d]);
    mine.push_back(p.h);
    mine.push_back((double)Id(sim, i));
  }
  int cnt = (int)mine.size(), size;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  std::vector<int> counts(size), displ(size, 0);
  MPI_Allgather(&cnt, 1, MPI_INT, counts.data(), 1, MPI_INT, PETSC_COMM_WORLD);
  for (int r = 1; r < size; r++) displ[r] = displ[r - 1] + counts[r - 1];
  std::vector<double> all(displ[size - 1] + counts[size - 1]);
  MPI_Allgatherv(mine.data(), cnt, MPI_DOUBLE, all.data(), counts.data(), displ.data(), MPI_DOUBLE, PETSC_COMM_WORLD);
  std::vector<Image> img;
  for (size_t q = 0; q < all.size(); q += CSPH_DIM + 2) {
    const PetscInt id = (PetscInt)all[q + CSPH_DIM + 1];
    PetscInt       s[CSPH_DIM];
    for (int k = 0; k < (CSPH_DIM == 2 ? 9 : 27); k++) { // shifts in -1..1 along periodic sides
      bool ok = true;
      for (int d = 0, kk = k; d < CSPH_DIM; d++, kk /= 3) {
        s[d] = kk % 3 - 1;
        ok   = ok && (s[d] == 0 || CsphDomainPeriodic(&dom, d));
      }
      if (!ok) continue;
      Image m;
      for (int d = 0; d < CSPH_DIM; d++) m.x[d] = all[q + d] + s[d] * (dom.hi[d] - dom.lo[d]);
      m.h   = all[q + CSPH_DIM];
      m.key = CsphRecordKey(id, CsphImageCode(s));
      img.push_back(m);
    }
  }
  const double reach = sim->ph.kernel.support * sim->rhs.hmax;
  for (int k = 0; k < CSPH_DIM; k++)
    for (int side = 0; side < 2; side++) {
      if (!CsphDomainMirror(&dom, k, side)) continue;
      const double wall = side ? dom.hi[k] : dom.lo[k];
      const size_t n0   = img.size();
      for (size_t q = 0; q < n0; q++) {
        if (!(std::fabs(img[q].x[k] - wall) < reach)) continue;
        Image m = img[q];
        m.x[k]  = 2.0 * wall - m.x[k];
        m.key += 1 << k;
        img.push_back(m);
      }
    }
  return img;
}

// Moves particles off the lattice and varies h (through eps) so the search sees every case; with
// mode 1, one particle in 61 expands 4.5-fold (h 2.1 times the rest, all within a factor 4: one
// grid, those visited apart by the search); with mode 2 h spreads over a factor 5.8 (levels of h; the
// largest support still well inside the periodic sides);
// the particles are then redistributed for the new smoothing lengths
void Jitter(CsphSim *sim, double dx, int mode)
{
  const bool  large = mode > 0;
  State       s     = GetState(sim);
  const Slots S(sim);
  for (PetscInt i = 0; i < s.n; i++) {
    PetscReal *x = &s.x[i * S.bs];
    x[S.x] += 0.3 * dx * Hash(Id(sim, i), 5);
    x[S.y] += 0.3 * dx * Hash(Id(sim, i), 6);
    x[S.eps] = mode == 2 ? 1.75 * Hash(Id(sim, i), 7) - 0.75
                         : 0.4 * Hash(Id(sim, i), 7) + (mode == 1 && Id(sim, i) % 61 == 0 ? 1.5 : 0.0);
  }
  if (large) Redistribute(sim, s);
  else RestoreState(sim, s);
}
} // namespace

TEST_CASE("every pair within the kernel support is visited once (periodic sides, walls, axis, corners)", "[neighbours]")
{
  const char *kBase =
    " -csph_materials gas -csph_progress 0 -csph_dx 0.02 -csph_nbodies 1 -csph_body0_rho 1 -csph_body0_p 1";
  for (int mode : {0, 1, 2})
    for (const char *scene :
         {" -csph_geometry planar -csph_domain 0,0.4,0,0.3 -csph_bc_xlo periodic -csph_bc_xhi periodic"
          " -csph_bc_ylo wall -csph_bc_yhi wall -csph_body0_box 0,0.4,0,0.3",
          " -csph_geometry planar -csph_domain 0,0.3,0,0.3 -csph_bc_xlo wall -csph_bc_xhi wall"
          " -csph_bc_ylo wall -csph_bc_yhi wall -csph_body0_box 0,0.3,0,0.3",
          " -csph_geometry axisymmetric -csph_domain 0,0.3,0,0.2 -csph_bc_xhi wall -csph_bc_ylo periodic"
          " -csph_bc_yhi periodic -csph_body0_box 0,0.3,0,0.2"}) {
      CsphSim *sim = MakeSim(std::string(kBase) + scene);
      REQUIRE(sim);
      Jitter(sim, 0.02, mode);
      Rhs(sim); // records, mirrors and cell lists of this state
      Pairs                         visited, expected;
      std::pair<Pairs *, CsphSim *> ctx(&visited, sim);
      REQUIRE(CsphRHSVisitPairs(&sim->rhs, Visitor, &ctx) == 0);
      const std::vector<Image> img = AllImages(sim);
      for (PetscInt i = 0; i < NOwn(sim); i++) {
        const CsphPart &a              = Rec(sim, i);
        const PetscInt  zero[CSPH_DIM] = {0};
        const long long self           = CsphRecordKey(Id(sim, i), CsphImageCode(zero));
        for (const Image &b : img) {
          if (b.key == self) continue;
          PetscReal dx[CSPH_DIM];
          for (int d = 0; d < CSPH_DIM; d++) dx[d] = a.x[d] - b.x[d];
          const double r2 = CsphDot(dx, dx), hab = 0.5 * (a.h + b.h);
          if (r2 < 4.0 * hab * hab && r2 != 0.0) expected.push_back({Id(sim, i), b.key});
        }
      }
      std::sort(visited.begin(), visited.end());
      std::sort(expected.begin(), expected.end());
      long long nv = (long long)visited.size(), ne = (long long)expected.size(), dup = 0;
      for (size_t q = 1; q < visited.size(); q++) dup += visited[q] == visited[q - 1];
      INFO(scene << (mode == 1   ? " (a few large h)"
                     : mode == 2 ? " (h over a factor 5.8)"
                                 : "")
                 << ": " << nv << " visits, " << ne << " pairs by brute force, " << dup << " duplicates, "
                 << sim->rhs.cl.nlarge << " large records, " << sim->rhs.cl.nlev << " levels");
      long long tot[3] = {ne, (long long)sim->rhs.cl.nlarge, (long long)sim->rhs.cl.nlev}; // one rank may own nothing
      MPI_Allreduce(MPI_IN_PLACE, tot, 3, MPI_LONG_LONG, MPI_SUM, PETSC_COMM_WORLD);
      if (mode == 1) CHECK(tot[1] > 0); // the second phase of the one-grid search was exercised
      int size;
      MPI_Comm_size(PETSC_COMM_WORLD, &size);
      CHECK((tot[2] > size) == (mode == 2)); // levels of h exactly when h spans more than a factor 4
      CHECK(dup == 0);
      CHECK(visited == expected);
      CHECK(tot[0] > 0);
      CsphSimDestroy(&sim);
    }
}

namespace {
void MarkGhost(const CsphPart *a, const CsphPart *b, void *ctx)
{
  auto          *c = (std::pair<std::vector<char> *, CsphSim *> *)ctx;
  const PetscInt n = c->second->rhs.rec.nown, nreal = n + c->second->rhs.rec.nhalo;
  const PetscInt s[2] = {a->src, b->src};
  for (int q = 0; q < 2; q++) // a halo ghost (not a mirror) paired with an owned particle
    if (s[q] >= n && s[q] < nreal && s[1 - q] < n) (*c->first)[s[q] - n] = 1;
}
} // namespace

TEST_CASE("the halo sends a particle only as far as it and the receiving cell reach", "[neighbours][halo]")
{
  // A periodic box whose right quarter is expanded (h four times the rest): the coarse cells are
  // sized for that h. Sending every particle of a cell next to another rank (or across a period)
  // the cell's whole width, as before this test, gave 5.4 ghosts per ghost that any owned particle
  // pairs with on 1 rank (the periodic images), 6.6 on 2, 7.6 on 3; a reach that follows each
  // particle's h and the largest h of the receiving cell gives 1.9, 2.1, 2.2 (measured). The bound
  // 3 lies between.
  CsphSim *sim = MakeSim(
    std::string(" -csph_materials gas -csph_progress 0 -csph_dx 0.01 -csph_nbodies 1 -csph_body0_rho 1"
                " -csph_body0_p 1") +
    kPeriodicBox);
  REQUIRE(sim);
  State       s = GetState(sim);
  const Slots S(sim);
  for (PetscInt i = 0; i < s.n; i++) s.x[i * S.bs + S.eps] = s.x[i * S.bs + S.x] > 0.3 ? 2.8 : 0.0;
  Redistribute(sim, s);
  Rhs(sim);
  std::vector<char>                         used(sim->rhs.rec.nhalo + 1, 0);
  std::pair<std::vector<char> *, CsphSim *> ctx(&used, sim);
  REQUIRE(CsphRHSVisitPairs(&sim->rhs, MarkGhost, &ctx) == 0);
  long long cnt[2] = {(long long)sim->rhs.rec.nhalo, 0};
  for (PetscInt q = 0; q < sim->rhs.rec.nhalo; q++) cnt[1] += used[q];
  MPI_Allreduce(MPI_IN_PLACE, cnt, 2, MPI_LONG_LONG, MPI_SUM, PETSC_COMM_WORLD);
  INFO(cnt[0] << " ghosts, " << cnt[1] << " of them paired with an owned particle");
  REQUIRE(cnt[1] > 0);
  CHECK((double)cnt[0] / (double)cnt[1] < 3.0);
  CsphSimDestroy(&sim);
}
