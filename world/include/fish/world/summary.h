#pragma once
/// \file
/// summary.json: what a run did and the gait and path figures of its fish, from the streaming
/// meters. One fish: a flat object (the keys of fishsim run since issue 2, plus the new ones).
/// Several: the run's keys, `aggregate` (mean, standard deviation, min and max over the fish of
/// each figure) and `per_fish` (each fish's figures under the single-fish keys).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "fish/world/world.h"

namespace fish::world {

/// How the run ended and what it cost.
struct RunInfo {
  bool complete = true;      ///< Ran to simulation.duration.
  std::string failure;       ///< Why not (a step failure, with the fish), "" when complete.
  int failed_fish = -1;      ///< The fish whose step failed, -1 when none did.
  bool interrupted = false;  ///< Stopped on request (a signal) before the end.
  double wall_s = 0.0;       ///< Wall-clock time of the run, s.
};

/// The figures of fish i as JSON: distance_bl, steady, time_to_steady_s, steady_window_s,
/// mean_speed_bl_per_s, tail_beat_frequency_hz, tail_beat_amplitude_bl, stride_length_bl,
/// strouhal, tail_excursion_bl, strouhal_world, slip, heading_change_deg, turns (each with its
/// speed_before_bl_per_s, speed_ratio_max and speed_ratio_min), min_turn_radius_bl,
/// final_speed_bl_per_s, energy (the energy budget: units, total, per_beat; docs/energy.md).
nlohmann::ordered_json FishSummary(const World& world, int i);

/// The whole summary of the world now.
nlohmann::ordered_json Summary(const World& world, const RunInfo& info);

/// The hash of every fish's state: sim::StateHash of the fish for one fish, else FNV-1a over
/// the fish's hashes in world order.
std::uint64_t WorldStateHash(const World& world);

}  // namespace fish::world
