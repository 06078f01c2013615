// NLopt's Nelder-Mead and Sbplx on the unit box: one point per batch (the methods are
// sequential), bounds handled by NLopt itself.

#include <nlopt.hpp>

#include "search_internal.h"

namespace fish::tune::internal {
namespace {

// NLopt's callback: one evaluation through the tracker; a stop request ends the run.
double Objective(unsigned n, const double* x, double* /*grad*/, void* data) {
  Tracker& t = *static_cast<Tracker*>(data);
  if (t.stop_requested() || t.left() <= 0) throw nlopt::forced_stop();
  return t({std::vector<double>(x, x + n)}).front();
}

// One NLopt run from x0 with the given initial step, until it converges or the budget ends.
void RunOnce(Tracker& t, const std::vector<double>& x0) {
  const SearchOptions& o = t.options();
  const unsigned n = static_cast<unsigned>(x0.size());
  nlopt::opt opt(o.method == config::TuneMethod::kSbplx ? nlopt::LN_SBPLX : nlopt::LN_NELDERMEAD,
                 n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(Objective, &t);
  opt.set_maxeval(t.left());
  opt.set_xtol_abs(o.xtol);
  opt.set_initial_step(o.sigma0);
  std::vector<double> x = x0;
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {       // stop requested or budget spent
  } catch (const nlopt::roundoff_limited&) {  // converged as far as round-off allows
  }
}

}  // namespace

void SearchNlopt(Tracker& t) {
  const SearchOptions& o = t.options();
  // Neither method draws random numbers here (the initial step is given), but NLopt's
  // generator is seeded anyway so that a future method would be reproducible too.
  nlopt::srand(o.seed);
  RunOnce(t, o.x0);
  // Restarts: a simplex collapses (on a bound, in a curved valley) long before the budget ends;
  // a fresh one from the best point costs n + 1 evaluations. Go on while restarts improve.
  const int n = static_cast<int>(o.x0.size());
  while (o.restarts && t.left() > n + 1 && !t.stop_requested()) {
    const double before = t.result().best_f;
    const std::vector<double> from = t.result().best_x;
    ++t.result().restarts;
    RunOnce(t, from);
    if (!(t.result().best_f < before)) return;
  }
}

}  // namespace fish::tune::internal
