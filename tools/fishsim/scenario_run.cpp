#include "fishsim/scenario_run.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "fish/sim/controller.h"
#include "fish/sim/gait.h"
#include "fish/sim/metrics.h"
#include "fish/sim/model.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"
#include "fishsim/checkpoint.h"

namespace fishsim {
namespace {

using fish::sim::Vec3;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Shortest round-trip text of a double: deterministic and exact.
void Put(std::string& line, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, r.ptr);
}

std::string Hex(std::uint64_t h) {
  char buf[19];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

const char* kGroupNames[6] = {"front_left",   "front_right", "middle_left",
                              "middle_right", "back_left",   "back_right"};

// Writes text to path.tmp; throws std::runtime_error when it cannot be written whole.
void WriteTemp(const std::filesystem::path& tmp, const std::string& text) {
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + tmp.string());
}

}  // namespace

RunOutcome RunScenario(const fish::config::ScenarioDef& sc, const ScenarioRunOptions& opt) {
  RunOutcome outcome;
  const fish::sim::FishModel model = fish::sim::BuildModel(sc.fish).value();  // validated before
  const double L = model.body_length;
  fish::sim::StepParams params;
  params.dt = sc.simulation.dt_s;
  params.integrator = sc.simulation.integrator;
  params.added_mass_solver = sc.simulation.added_mass_solver;
  params.water = sc.water;
  params.fins = sc.fins;
  fish::sim::MotorController controller(sc.controller, sc.schedule);
  fish::sim::FishState state = fish::sim::RestState(model);
  fish::sim::Workspace ws(model);
  const bool nodes = opt.nodes || sc.output.nodes;

  const bool files = !opt.out_dir.empty();
  const std::filesystem::path dir(opt.out_dir);
  const std::filesystem::path csv_path = dir / "trajectory.csv";
  const std::filesystem::path csv_tmp = csv_path.string() + ".tmp";
  const std::filesystem::path summary_path = dir / "summary.json";
  std::ofstream csv;
  if (files) {
    std::filesystem::create_directories(dir);
    // A summary left from an earlier run must not sit next to this run's rows.
    std::filesystem::remove(summary_path);
    csv.open(csv_tmp, std::ios::binary | std::ios::trunc);
    if (!csv) throw std::runtime_error("cannot write " + csv_tmp.string());
  }

  // Header.
  std::string line =
      "t,com_x,com_y,com_z,yaw_deg,pitch_deg,roll_deg,speed_bl_per_s,tail_x,tail_y,tail_z,"
      "tail_offset_bl,action";
  for (const char* g : kGroupNames) line += std::string(",a_") + g;
  if (nodes)
    for (int i = 0; i < model.num_nodes(); ++i)
      for (const char* q : {"x", "y", "z"}) line += ",n" + std::to_string(i) + "_" + q;
  csv << line << "\n";

  // Per-step records for the gait figures.
  std::vector<double> ts, tail, yaws;
  std::vector<Vec3> com_path;
  std::vector<int> swimming;  // 1 while the controller swims
  double yaw_prev = fish::sim::ComputeAttitude(fish::sim::ComputeBodyFrame(model, state)).yaw;
  double yaw = yaw_prev;  // unwrapped
  double yaw0 = yaw;
  fish::sim::Action last_action = fish::sim::Action::kGlide;
  const std::uint64_t fingerprint = ScenarioFingerprint(sc);
  // Resume: the fish, the controller and the heading unwrapping continue from the checkpoint.
  if (opt.resume) {
    state = opt.resume->state;
    controller.Restore(opt.resume->controller);
    yaw_prev = opt.resume->yaw_prev;
    yaw = opt.resume->yaw;
    yaw0 = opt.resume->yaw0;
    last_action = opt.resume->last_action;
  }
  const std::int64_t checkpoint_steps =
      opt.checkpoint_every_s > 0
          ? std::max<std::int64_t>(1, std::llround(opt.checkpoint_every_s / params.dt))
          : 0;
  const std::filesystem::path checkpoint_dir = dir / "checkpoints";
  auto write_checkpoint = [&] {
    RunCheckpoint c{fingerprint, state, controller.state(), yaw_prev, yaw, yaw0, last_action};
    char name[40];
    std::snprintf(name, sizeof name, "ckpt_%012lld.txt", static_cast<long long>(state.step));
    std::filesystem::create_directories(checkpoint_dir);
    const std::filesystem::path path = checkpoint_dir / name;
    WriteTemp(path.string() + ".tmp", SerializeCheckpoint(c));
    std::filesystem::rename(path.string() + ".tmp", path);
  };

  auto write_row = [&](fish::sim::Action action, const fish::sim::MuscleCommand& cmd) {
    const fish::sim::BodyFrame f = fish::sim::ComputeBodyFrame(model, state);
    const fish::sim::Attitude a = fish::sim::ComputeAttitude(f);
    const Vec3 c = fish::sim::CenterOfMass(model, state);
    const Vec3 v = fish::sim::CenterOfMassVelocity(model, state);
    const Vec3 tip = fish::sim::TailTip(model, state);
    line.clear();
    for (double x : {state.time, c.x(), c.y(), c.z(), yaw * kRadToDeg, a.pitch * kRadToDeg,
                     a.roll * kRadToDeg, std::hypot(v.x(), v.z()) / L, tip.x(), tip.y(), tip.z(),
                     (tip - f.origin).dot(f.right) / L}) {
      Put(line, x);
      line += ',';
    }
    line += fish::sim::ActionName(action);
    for (double g : cmd.values) {
      line += ',';
      Put(line, g);
    }
    if (nodes)
      for (int i = 0; i < model.num_nodes(); ++i)
        for (int q = 0; q < 3; ++q) {
          line += ',';
          Put(line, state.positions(i, q));
        }
    csv << line << "\n";
  };

  const auto total = static_cast<std::int64_t>(std::llround(sc.simulation.duration_s / params.dt));
  // Gait records: every step, thinned for very long runs to at most about 2 million samples.
  const std::int64_t record_every = std::max<std::int64_t>(1, total / 2000000);
  const auto wall0 = std::chrono::steady_clock::now();
  auto last_progress = wall0;
  // The first row: the initial state, or on resume the checkpoint's state if the uninterrupted
  // run wrote a row there (so the two files agree row for row from that time on).
  if (files && (!opt.resume || state.step % sc.output.every == 0))
    write_row(last_action, state.activation);
  std::string failure;
  for (std::int64_t k = state.step; k < total; ++k) {
    const fish::sim::MuscleCommand cmd = controller.Update(state.time, params.dt, yaw);
    const fish::sim::Action action = controller.action();
    last_action = action;
    // The balance controller sets the pectoral fins from the attitude at the start of the step.
    const fish::sim::FinCommand fins =
        params.fins.enabled ? controller.Fins(model, state) : fish::sim::FinCommand{};
    const fish::sim::StepStatus st = fish::sim::Step(model, params, cmd, fins, state, ws);
    if (!st.ok()) {
      failure = st.Describe(model);
      break;
    }
    // Heading, unwrapped across the +-pi cut.
    const fish::sim::BodyFrame frame = fish::sim::ComputeBodyFrame(model, state);
    const double y = fish::sim::ComputeAttitude(frame).yaw;
    const double d = fish::sim::AngleStep(yaw_prev, y);
    yaw += d;
    yaw_prev = y;
    if (state.step % record_every == 0) {
      ts.push_back(state.time);
      yaws.push_back(yaw);
      tail.push_back(fish::sim::TailLateralOffset(model, state, frame));
      com_path.push_back(fish::sim::CenterOfMass(model, state));
      swimming.push_back(action == fish::sim::Action::kSwim);
    }
    if (files && state.step % sc.output.every == 0) write_row(action, cmd);
    if (files && checkpoint_steps > 0 && state.step % checkpoint_steps == 0 && state.step < total)
      write_checkpoint();
    if (!opt.quiet) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(250) || k + 1 == total) {
        std::fprintf(stderr, "\rrun: %5.1f%%  t = %.2f s",
                     100.0 * static_cast<double>(k + 1) / static_cast<double>(total), state.time);
        last_progress = now;
      }
    }
  }
  if (!opt.quiet) std::fprintf(stderr, "\n");
  if (files) {
    csv.flush();
    if (!csv) throw std::runtime_error("cannot write " + csv_tmp.string() + " (disk full?)");
    csv.close();
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // Steady swimming: the second half of the longest stretch of swimming.
  size_t best_begin = 0, best_len = 0;
  for (size_t k = 0; k < swimming.size();) {
    if (!swimming[k]) {
      ++k;
      continue;
    }
    size_t e = k;
    while (e < swimming.size() && swimming[e]) ++e;
    if (e - k > best_len) {
      best_len = e - k;
      best_begin = k;
    }
    k = e;
  }
  nlohmann::ordered_json s;
  s["complete"] = failure.empty();
  if (!failure.empty()) s["failure"] = failure;
  s["steps"] = state.step;
  s["sim_time_s"] = state.time;
  s["dt"] = params.dt;
  s["integrator"] = fish::sim::IntegratorName(params.integrator);
  s["body_length"] = L;
  const Vec3 c_end = com_path.empty() ? fish::sim::CenterOfMass(model, state) : com_path.back();
  const Vec3 c_start = fish::sim::CenterOfMass(model, fish::sim::RestState(model));
  s["distance_bl"] = std::hypot(c_end.x() - c_start.x(), c_end.z() - c_start.z()) / L;
  double f = 0, amp = 0, speed = 0;
  if (best_len >= 4) {
    const size_t a = best_begin + best_len / 2, b = best_begin + best_len - 1;
    std::vector<double> wt(ts.begin() + static_cast<long>(a),
                           ts.begin() + static_cast<long>(b) + 1);
    std::vector<double> wx(tail.begin() + static_cast<long>(a),
                           tail.begin() + static_cast<long>(b) + 1);
    const fish::sim::Oscillation o = fish::sim::MeasureOscillation(wt, wx);
    f = o.frequency_hz;
    amp = o.peak_to_peak / L;
    const Vec3 d = com_path[b] - com_path[a];
    speed = std::hypot(d.x(), d.z()) / (ts[b] - ts[a]) / L;
    s["steady_window_s"] = {ts[a], ts[b]};
  }
  s["mean_speed_bl_per_s"] = speed;
  s["tail_beat_frequency_hz"] = f;
  s["tail_beat_amplitude_bl"] = amp;
  s["stride_length_bl"] = f > 0 ? speed / f : 0.0;
  s["strouhal"] = speed > 0 ? f * amp / speed : 0.0;
  // Net heading change: the mean heading over the last tail beat (the head sways with every
  // beat), or over the last second when there is no beat, minus the initial heading.
  {
    const double window = f > 0 ? 1.0 / f : 1.0;
    double sum = 0;
    int count = 0;
    for (size_t k = yaws.size(); k-- > 0 && ts.back() - ts[k] < window;) {
      sum += yaws[k];
      ++count;
    }
    const double final_yaw = count > 0 ? sum / count : yaw;
    s["heading_change_deg"] = (final_yaw - yaw0) * kRadToDeg;
  }
  nlohmann::ordered_json turns = nlohmann::ordered_json::array();
  for (const fish::sim::TurnRecord& r : controller.turns()) {
    const double end = r.ended ? r.end_s : state.time;
    turns.push_back({{"commanded_deg", r.commanded_deg},
                     {"achieved_deg", r.achieved_deg},
                     {"start_s", r.start_s},
                     {"duration_s", end - r.start_s},
                     {"tail_beats", f > 0 ? (end - r.start_s) * f : 0.0},
                     {"timed_out", r.timed_out}});
  }
  s["turns"] = turns;
  const double radius = fish::sim::MinTurnRadius(com_path, 0.5 * L) / L;
  s["min_turn_radius_bl"] =
      std::isfinite(radius) ? nlohmann::ordered_json(radius) : nlohmann::ordered_json(nullptr);
  // Speed at the end: mean horizontal centre-of-mass speed over the last tail beat (or second).
  {
    const double window = f > 0 ? 1.0 / f : 1.0;
    size_t k = ts.size();
    while (k > 0 && ts.back() - ts[k - 1] < window) --k;
    double v_end = 0;
    if (!ts.empty() && k < ts.size() - 1) {
      const Vec3 d = com_path.back() - com_path[k];
      v_end = std::hypot(d.x(), d.z()) / (ts.back() - ts[k]) / L;
    }
    s["final_speed_bl_per_s"] = v_end;
  }
  s["wall_s"] = wall_s;
  s["state_hash"] = Hex(fish::sim::StateHash(state));
  // Both files complete as .tmp, then renamed: never a torn file, never a stale summary.
  if (files) {
    const std::filesystem::path summary_tmp = summary_path.string() + ".tmp";
    WriteTemp(summary_tmp, s.dump(2) + "\n");
    std::filesystem::rename(csv_tmp, csv_path);
    std::filesystem::rename(summary_tmp, summary_path);
  }
  outcome.summary = s;
  outcome.exit_code = failure.empty() ? 0 : 3;
  return outcome;
}

}  // namespace fishsim
