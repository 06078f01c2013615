#include "fish/world/summary.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "fish/world/energy_budget.h"
#include "fnv.h"

namespace fish::world {
namespace {

// A number, or null when there is none.
nlohmann::ordered_json OrNull(bool has, double v) {
  return has ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

// Each turn: the controller's record, the tail beats counted during it and its speed against
// the speed before it (null until a whole half second of the turn has passed).
nlohmann::ordered_json Turns(const Swimmer& s, const FishFigures& f) {
  nlohmann::ordered_json turns = nlohmann::ordered_json::array();
  const double now = s.state().time;
  const std::vector<sim::TurnRecord>& records = s.controller().turns();
  for (size_t k = 0; k < records.size(); ++k) {
    const sim::TurnRecord& r = records[k];
    const double end = r.ended ? r.end_s : now;
    // Steps x dt, as every time is (end - start would carry their round-off).
    const double duration = static_cast<double>(std::llround((end - r.start_s) / s.dt())) * s.dt();
    const bool metered = k < f.turn_speeds.size();
    const TurnSpeedMeter speed = metered ? f.turn_speeds[k] : TurnSpeedMeter();
    const double L = s.model().body_length;
    turns.push_back({{"commanded_deg", r.commanded_deg},
                     {"achieved_deg", r.achieved_deg},
                     {"settled_deg", r.settled_deg},
                     {"start_s", r.start_s},
                     {"duration_s", duration},
                     {"tail_beats", k < f.turn_tail_beats.size() ? f.turn_tail_beats[k] : 0.0},
                     {"speed_before_bl_per_s", OrNull(metered, speed.before() / L)},
                     {"speed_ratio_max", OrNull(speed.measured(), speed.max_ratio())},
                     {"speed_ratio_min", OrNull(speed.measured(), speed.min_ratio())},
                     {"timed_out", r.timed_out},
                     {"interrupted", r.interrupted}});
  }
  return turns;
}

// A Ledger as {key: value} in EnergyTerm order.
nlohmann::ordered_json LedgerJson(const Ledger& ledger) {
  nlohmann::ordered_json j;
  for (int k = 0; k < kLedgerSize; ++k)
    j[EnergyTermKey(static_cast<EnergyTerm>(k))] = ledger[static_cast<size_t>(k)];
  return j;
}

// The energy budget (docs/energy.md): the run's totals and, over the gait's window, the mean per
// tail beat.
nlohmann::ordered_json Energy(const FishFigures& f) {
  nlohmann::ordered_json j;
  j["units"] = "mass x length^2 / s^2";
  j["total"] = LedgerJson(f.energy);
  j["per_beat"] =
      f.gait.beats > 0 ? LedgerJson(f.gait.ledger_per_beat) : nlohmann::ordered_json(nullptr);
  // Lighthill's Froude efficiency T U / P over the gait's beats: the thrust's work over the work
  // the undulation does on the water (reactive water only; null without it or without beats).
  const Ledger& b = f.gait.ledger_per_beat;
  const double p = -b[static_cast<size_t>(EnergyTerm::kUndulation)];
  j["froude_efficiency"] =
      f.gait.beats > 0 && p > 0
          ? nlohmann::ordered_json(b[static_cast<size_t>(EnergyTerm::kThrust)] / p)
          : nlohmann::ordered_json(nullptr);
  return j;
}

// The run's own keys, first in every summary.
void RunKeys(nlohmann::ordered_json& s, const World& world, const RunInfo& info) {
  s["complete"] = info.complete;
  if (info.interrupted) s["interrupted"] = true;
  if (!info.failure.empty()) s["failure"] = info.failure;
  if (world.size() > 1 && info.failed_fish >= 0) s["failed_fish"] = info.failed_fish;
  s["steps"] = world.step();
  s["sim_time_s"] = world.time();
  s["dt"] = world.params().dt;
  s["integrator"] = sim::IntegratorName(world.params().integrator);
}

// mean, std (population), min, max of one figure over the fish.
nlohmann::ordered_json Spread(const std::vector<double>& v) {
  double sum = 0, lo = v.front(), hi = v.front();
  for (double x : v) {
    sum += x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  const double mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return {{"mean", mean},
          {"std", std::sqrt(ss / static_cast<double>(v.size()))},
          {"min", lo},
          {"max", hi}};
}

}  // namespace

nlohmann::ordered_json FishSummary(const World& world, int i) {
  const Swimmer& s = world.fish(i);
  const FishFigures f = s.Figures();
  nlohmann::ordered_json j;
  j["body_length"] = s.model().body_length;
  j["distance_bl"] = f.distance_bl;
  j["steady"] = f.gait.steady;
  if (f.gait.beats > 0) {
    j["time_to_steady_s"] = f.gait.steady
                                ? nlohmann::ordered_json(f.gait.window_start_s - f.gait.start_s)
                                : nlohmann::ordered_json(nullptr);
    j["steady_window_s"] = {f.gait.window_start_s, f.gait.window_end_s};
    j["steady_window_beats"] = f.gait.beats;
  }
  j["mean_speed_bl_per_s"] = f.mean_speed_bl_per_s;
  j["tail_beat_frequency_hz"] = f.tail_beat_frequency_hz;
  j["tail_beat_amplitude_bl"] = f.tail_beat_amplitude_bl;
  j["stride_length_bl"] = f.stride_length_bl;
  j["strouhal"] = f.strouhal;
  j["tail_excursion_bl"] = f.tail_excursion_bl;
  j["strouhal_world"] = f.strouhal_world;
  j["slip"] = OrNull(f.slip.has_value(), f.slip.value_or(0.0));
  j["heading_change_deg"] = f.heading_change_deg;
  j["turns"] = Turns(s, f);
  j["min_turn_radius_bl"] =
      OrNull(f.min_turn_radius_bl.has_value(), f.min_turn_radius_bl.value_or(0.0));
  j["final_speed_bl_per_s"] = f.final_speed_bl_per_s;
  j["energy"] = f.energy_audited ? Energy(f) : nlohmann::ordered_json(nullptr);
  return j;
}

nlohmann::ordered_json Summary(const World& world, const RunInfo& info) {
  nlohmann::ordered_json s;
  RunKeys(s, world, info);
  if (world.size() == 1) {
    const nlohmann::ordered_json f = FishSummary(world, 0);
    for (const auto& [k, v] : f.items()) s[k] = v;
  } else {
    s["fish"] = world.size();
    if (world.scenario().school) s["school_seed"] = world.scenario().school->seed;
    nlohmann::ordered_json per = nlohmann::ordered_json::array();
    for (int i = 0; i < world.size(); ++i) {
      nlohmann::ordered_json f = {{"fish", i}};
      const nlohmann::ordered_json figures = FishSummary(world, i);
      for (const auto& [k, v] : figures.items()) f[k] = v;
      per.push_back(std::move(f));
    }
    // Aggregates over the fish of every numeric figure, in index order.
    nlohmann::ordered_json agg;
    for (const char* key :
         {"distance_bl", "mean_speed_bl_per_s", "tail_beat_frequency_hz", "tail_beat_amplitude_bl",
          "stride_length_bl", "strouhal", "tail_excursion_bl", "strouhal_world",
          "heading_change_deg", "final_speed_bl_per_s"}) {
      std::vector<double> v;
      for (const auto& f : per) v.push_back(f[key].get<double>());
      agg[key] = Spread(v);
    }
    int steady = 0;
    for (const auto& f : per) steady += f["steady"].get<bool>() ? 1 : 0;
    agg["steady_fish"] = steady;
    s["aggregate"] = agg;
    s["per_fish"] = per;
  }
  s["threads"] = world.threads();
  s["wall_s"] = info.wall_s;
  s["state_hash"] = internal::Hex64(WorldStateHash(world));
  return s;
}

std::uint64_t WorldStateHash(const World& world) {
  if (world.size() == 1) return sim::StateHash(world.fish(0).state());
  std::uint64_t h = internal::kFnvOffset;
  for (int i = 0; i < world.size(); ++i) {
    // Byte by byte, least significant first (the little-endian bytes of the hash).
    const std::uint64_t f = sim::StateHash(world.fish(i).state());
    unsigned char bytes[8];
    for (int b = 0; b < 8; ++b) bytes[b] = static_cast<unsigned char>(f >> (8 * b));
    h = internal::Fnv(h, bytes, sizeof bytes);
  }
  return h;
}

}  // namespace fish::world
