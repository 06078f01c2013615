#pragma once
// LayOutSwimmers with the culprit of a failure, so that the loader can point at it (internal to
// fish::config).

#include <optional>
#include <string>
#include <vector>

#include "fish/config/scenario.h"

namespace fish::config::internal {

/// Index of the swimmer a layout failure names; kLayoutSchool when it names the school (or the
/// scenario's fish).
inline constexpr int kLayoutSchool = -1;

/// What went wrong, and where.
struct LayoutFailure {
  std::string message;          ///< As LayOutSwimmers reports it.
  int swimmer = kLayoutSchool;  ///< The swimmer named first in the message, or kLayoutSchool.
};

/// The fish of a layout, or why there are none.
struct Layout {
  std::vector<SwimmerDef> fish;          ///< As LayOutSwimmers returns them (empty on failure).
  std::optional<LayoutFailure> failure;  ///< Set when the layout failed.
};

/// LayOutSwimmers, with the culprit.
Layout LayOut(const ScenarioDef& scenario);

}  // namespace fish::config::internal
