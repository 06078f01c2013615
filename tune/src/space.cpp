#include "fish/tune/space.h"

#include <algorithm>
#include <cmath>

namespace fish::tune {

double ToValue(const config::TuneParamDef& p, double u) {
  u = std::clamp(u, 0.0, 1.0);
  double v = p.log ? std::exp(std::log(p.min) + u * (std::log(p.max) - std::log(p.min)))
                   : p.min + u * (p.max - p.min);
  v = std::clamp(v, p.min, p.max);  // exp/log round-off must not leave the bounds
  if (p.integer) v = std::clamp(std::round(v), std::ceil(p.min), std::floor(p.max));
  return v;
}

double ToUnit(const config::TuneParamDef& p, double value) {
  const double u = p.log ? (std::log(value) - std::log(p.min)) / (std::log(p.max) - std::log(p.min))
                         : (value - p.min) / (p.max - p.min);
  return std::clamp(u, 0.0, 1.0);
}

std::vector<double> ToValues(const std::vector<config::TuneParamDef>& params,
                             const std::vector<double>& u) {
  std::vector<double> v(params.size());
  for (size_t i = 0; i < params.size(); ++i) v[i] = ToValue(params[i], u[i]);
  return v;
}

std::vector<std::string> Overrides(const std::vector<config::TuneParamDef>& params,
                                   const std::vector<double>& values) {
  std::vector<std::string> out;
  for (size_t i = 0; i < params.size(); ++i)
    out.push_back(config::TuneOverride(params[i], values[i]));
  return out;
}

}  // namespace fish::tune
