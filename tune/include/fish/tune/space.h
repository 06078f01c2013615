#pragma once
/// \file
/// The search space: each tuned value as a coordinate of the unit box [0, 1]^n, so that every
/// optimizer sees parameters of equal scale (CMA-ES's sigma0 is a fraction of each range).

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
/// handling of the CMA-ES search, whose samples may leave the box.
double Reflect(double x);

}  // namespace fish::tune
