#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cmaes_module.h"
#include "search_internal.h"

namespace fish::tune {
namespace internal {

std::vector<double> Tracker::operator()(const std::vector<std::vector<double>>& xs) {
  std::vector<double> v = f_(xs);
  if (v.size() != xs.size()) throw std::logic_error("the objective returned a wrong count");
  ++result_.batches;
  for (size_t k = 0; k < xs.size(); ++k) {
    ++result_.evaluations;
    if (v[k] < result_.best_f || result_.best_x.empty()) {
      result_.best_f = v[k];
      result_.best_x = xs[k];
    }
  }
  return v;
}

}  // namespace internal

int DefaultPopulation(int n) {
  return std::max(5, 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(n)))));
}

SearchResult Search(const BatchObjective& f, const SearchOptions& o) {
  if (o.x0.empty()) throw std::invalid_argument("Search: x0 is empty");
  internal::Tracker t(f, o);
  if (o.method == config::TuneMethod::kCmaes)
    internal::LoadSearchCmaes()(
        t, o.population > 0 ? o.population : DefaultPopulation(static_cast<int>(o.x0.size())));
  else
    internal::SearchNlopt(t);
  t.result().stopped = t.stop_requested();
  return t.result();
}

}  // namespace fish::tune
