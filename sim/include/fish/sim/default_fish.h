#pragma once
/// \file
/// The default fish: docs/model.md section m (Tu's figures as carried by a public
/// reimplementation).

#include "fish/sim/fish_def.h"

namespace fish::sim {

/// The section m fish in Tu's units: 23 nodes (nose, five rings of four, two tail-fin tips), 91
/// units (46 cross, 33 other, 12 muscle), 24 outer faces, body length 26 length units along x,
/// total mass 107.03 mass units; elasticity cross 38, muscle 28, other 30; viscosity 0.1 for all.
/// Time is in seconds. Node numbering and face orientation as documented in default_fish.cpp.
FishDef DefaultFishDef();

}  // namespace fish::sim
