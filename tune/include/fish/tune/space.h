#pragma once
/// \file
/// The search space: each tuned value as a coordinate of the unit box [0, 1]^n, so that every
/// optimizer sees parameters of equal scale (CMA-ES's sigma0 is a fraction of each range).

#include <cmath>
#include <string>
#include <vector>

#include "fish/config/tune_file.h"

namespace fish::tune {

/// The value of param at unit coordinate u in [0, 1]: linear or logarithmic between min and
/// max, rounded for integers; in the parameter's unit.
double ToValue(const config::TuneParamDef& param, double u);

/// The unit coordinate of a value in [min, max] (the inverse of ToValue before rounding).
double ToUnit(const config::TuneParamDef& param, double value);

/// Every parameter's value at the point u of the unit box (u.size() == params.size()).
std::vector<double> ToValues(const std::vector<config::TuneParamDef>& params,
                             const std::vector<double>& u);

/// The --set overrides "PATH=VALUE" that put the parameters at these values.
std::vector<std::string> Overrides(const std::vector<config::TuneParamDef>& params,
                                   const std::vector<double>& values);

/// x folded into [0, 1] by reflection at both ends (a triangle wave of period 2): the bound
/// handling of the CMA-ES search, whose samples may leave the box. Inline: the CMA-ES module,
/// loaded at run time, calls it and links nothing of fish::tune (tune/src/cmaes_module.h).
inline double Reflect(double x) {
  if (!std::isfinite(x)) return 0.5;
  double r = std::fmod(std::fabs(x), 2.0);  // period 2, symmetric about 0
  return r > 1.0 ? 2.0 - r : r;
}

}  // namespace fish::tune
