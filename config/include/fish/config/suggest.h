#pragma once
/// \file
/// "Did you mean": the closest of a list of names to a misspelt one (for key and figure
/// messages in config and tune).

#include <cstddef>
#include <string>
#include <vector>

namespace fish::config {

/// Levenshtein distance between a and b (insertions, deletions and substitutions, each 1).
std::size_t EditDistance(const std::string& a, const std::string& b);

/// The first name of `names` at the smallest edit distance from `given` when that distance is
/// below `below`; "" when none is that close.
std::string ClosestName(const std::string& given, const std::vector<std::string>& names,
                        std::size_t below);

}  // namespace fish::config
