#pragma once
/// \file
/// trajectory.csv, streamed: a header, then one row per fish per written step, numbers in
/// shortest round-trip form (std::to_chars: exact and byte-identical from run to run). With one
/// fish the columns are those of fishsim run since issue 2, plus heading_deg after yaw_deg since
/// issue 11 (Swimmer::beat_heading: the heading averaged over the last tail beat); with several,
/// a first column `fish` (the fish's index in world order) and one row per fish per written
/// step, fish in index order: one file that pandas reads as it is
/// (`read_csv(...).groupby("fish")`).

#include <fstream>
#include <string>

#include "fish/world/world.h"

namespace fish::world {

/// Streams rows to an open file; the caller owns naming and renaming.
class TrajectoryWriter {
 public:
  /// Writes to `out` (opened binary); fish_column adds the `fish` column; nodes adds every
  /// node's position (n<i>_x, n<i>_y, n<i>_z for the largest body's nodes; a fish with fewer
  /// nodes leaves the rest of its row's node cells empty, so every row has the header's fields).
  TrajectoryWriter(std::ostream& out, const World& world, bool fish_column, bool nodes);
  /// The header row.
  void Header();
  /// One row per fish for the world's current state.
  void Rows(const World& world);
  /// One row of fish i.
  void Row(const World& world, int i);

 private:
  std::ostream& out_;
  bool fish_column_, nodes_;
  int num_nodes_;
  std::string line_;
};

}  // namespace fish::world
