// pagmo 2's CMA-ES on the unit box, one generation per batch, with IPOP restarts.
//
// pagmo 2.18's cmaes evaluates its offspring one by one inside evolve(). To hand a whole
// generation to the caller as one batch, each generation is run twice: first a copy of the
// algorithm (same random state, same memory) evolves a copy of the population against a problem
// that only records the points asked for; those points are evaluated as one batch; then the
// algorithm itself evolves the population, and the problem answers from the batch's values. A
// generation draws its points before it evaluates any, so both passes ask for the same points,
// bit for bit. Samples may leave the box (force_bounds would clip them and, as pagmo's source
// says, spoil the covariance update); the objective is evaluated at their reflection into the
// box, so the problem the search sees is defined everywhere and its optimum is the box's.
//
// This file is the module libfish_tune_cmaes.so, which fish::tune loads when a CMA-ES search
// starts (cmaes_module.cpp): loading libpagmo runs its static initialisers, which copy its
// benchmark problems' tables (about 15 MB) and cost every process that links it about 50 ms.
// The module calls into fish::tune only through the Tracker's virtual call and inline code.

#include <map>
#include <memory>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <random>
#include <stdexcept>

#include "fish/tune/space.h"
#include "search_internal.h"

namespace fish::tune::internal {
namespace {

// The values of one generation, shared by the problem copies pagmo makes.
struct Ledger {
  bool recording = false;
  std::vector<std::vector<double>> asked;        // recording: the points asked for
  std::map<std::vector<double>, double> values;  // answering: point -> objective
};

// A pagmo user-defined problem on [0, 1]^n that records or answers from the ledger.
struct LedgerProblem {
  std::shared_ptr<Ledger> ledger;
  unsigned dim = 1;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    if (ledger->recording) {
      ledger->asked.push_back(x);
      return {0.0};
    }
    const auto it = ledger->values.find(x);
    if (it == ledger->values.end())
      throw std::logic_error("cmaes asked for a point its dry run did not draw");
    return {it->second};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dim, 0.0), pagmo::vector_double(dim, 1.0)};
  }
};

// The batch at the points' reflections into the box, remembered in the ledger by the points.
void EvaluateInto(Tracker& t, Ledger& ledger, const std::vector<std::vector<double>>& xs) {
  std::vector<std::vector<double>> inside = xs;
  for (auto& x : inside)
    for (double& c : x) c = Reflect(c);
  const std::vector<double> v = t(inside);
  for (size_t k = 0; k < xs.size(); ++k) ledger.values[xs[k]] = v[k];
}

// The first population of a run: x0 (first run only) and uniform points of the box.
std::vector<std::vector<double>> FirstPoints(const SearchOptions& o, int lam, bool with_x0,
                                             std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> xs;
  if (with_x0) xs.push_back(o.x0);
  while (static_cast<int>(xs.size()) < lam) {
    std::vector<double> x(o.x0.size());
    for (double& c : x) c = u(rng);
    xs.push_back(x);
  }
  return xs;
}

// One CMA-ES run of lam offspring per generation until it converges or the budget ends.
// Returns false when it ended for want of budget or a stop.
bool RunOnce(Tracker& t, int lam, unsigned seed, bool with_x0, std::mt19937_64& rng) {
  const SearchOptions& o = t.options();
  const unsigned n = static_cast<unsigned>(o.x0.size());
  auto ledger = std::make_shared<Ledger>();
  pagmo::problem prob{LedgerProblem{ledger, n}};
  pagmo::population pop(prob, 0u, seed);
  const std::vector<std::vector<double>> first = FirstPoints(o, lam, with_x0, rng);
  if (t.left() < lam || t.stop_requested()) return false;
  EvaluateInto(t, *ledger, first);
  for (const auto& x : first) pop.push_back(x, {ledger->values.at(x)});
  // One generation per evolve call; memory keeps the adaptation between calls.
  pagmo::algorithm algo{
      pagmo::cmaes(1u, -1, -1, -1, -1, o.sigma0, 1e-12, o.xtol, true, false, seed)};
  while (true) {
    if (t.left() < lam || t.stop_requested()) return false;
    // The dry run: which points this generation draws.
    pagmo::algorithm dry = algo;
    ledger->recording = true;
    ledger->asked.clear();
    dry.evolve(pop);
    ledger->recording = false;
    if (ledger->asked.empty()) return true;  // converged (xtol or ftol): no generation drawn
    ledger->values.clear();
    EvaluateInto(t, *ledger, ledger->asked);
    pop = algo.evolve(pop);
  }
}

}  // namespace

void SearchCmaes(Tracker& t, int population) {
  const SearchOptions& o = t.options();
  int lam = population;
  std::mt19937_64 rng(o.seed);
  for (int run = 0;; ++run) {
    const unsigned seed = static_cast<unsigned>(rng());
    if (!RunOnce(t, lam, seed, run == 0, rng)) return;
    if (!o.restarts) return;
    // IPOP: a converged run restarts from fresh uniform points with twice the offspring.
    ++t.result().restarts;
    lam *= 2;
  }
}

}  // namespace fish::tune::internal

// The module's one entry (cmaes_module.h): SearchCmaes under a name dlsym can find.
extern "C" __attribute__((visibility("default"))) void FishTuneSearchCmaes(
    fish::tune::internal::Tracker& t, int population) {
  fish::tune::internal::SearchCmaes(t, population);
}
