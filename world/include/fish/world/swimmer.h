#pragma once
/// \file
/// One fish of a world (docs/architecture.md section 11): its body (a model shared with every fish
/// of the same body), its state and workspace, its motor controller and schedule, the unwrapping of
/// its heading, and the streaming meters of its gait and path. Advance() is one step of the
/// scenario loop: controller -> fins -> sim::Step -> heading -> meters.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/sim/controller.h"
#include "fish/sim/energy.h"
#include "fish/sim/model.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"
#include "fish/world/beat_meter.h"
#include "fish/world/path_meter.h"

namespace fish::world {

/// The summary figures of one fish (summary.json; units in the names: BL = body lengths).
struct FishFigures {
  double distance_bl = 0.0;  ///< Start to now, horizontal chord of the centre of mass.
  /// The gait of the longest stretch of swimming (BeatMeter): steady window, speed, beat.
  StretchFigures gait;
  double mean_speed_bl_per_s = 0.0;     ///< gait.speed in body lengths / s.
  double tail_beat_frequency_hz = 0.0;  ///< gait.frequency_hz.
  double tail_beat_amplitude_bl = 0.0;  ///< Body-frame tail offset peak to peak.
  double stride_length_bl = 0.0;        ///< Speed / frequency, body lengths per beat.
  double strouhal = 0.0;                ///< frequency x body-frame amplitude / speed.
  double tail_excursion_bl = 0.0;       ///< World-frame tail excursion peak to peak.
  double strouhal_world = 0.0;          ///< frequency x world-frame excursion / speed.
  /// Slip U/V: the steady speed over the body wave's speed (gait.wave_speed), 0..1 for a fish
  /// that swims by its wave; none without a steady state or a measured wave.
  std::optional<double> slip;
  /// Mean heading over the last beat period (1 / frequency, or 1 s) minus the initial heading.
  double heading_change_deg = 0.0;
  /// Smallest turn radius; none when the run was straight: the beat-filtered heading
  /// (Swimmer::beat_heading) stayed within Swimmer::kStraightRangeDeg from lowest to highest.
  std::optional<double> min_turn_radius_bl;
  double final_speed_bl_per_s = 0.0;  ///< Chord speed over the last beat period (or 1 s).
  /// Tail beats during each turn of controller().turns() (same order), counted by a BeatCounter
  /// from the turn's start to its end (or now): whole beats plus the parts cut at either end.
  std::vector<double> turn_tail_beats;
  /// The speed during each turn against the speed before it (TurnSpeedMeter), same order.
  std::vector<TurnSpeedMeter> turn_speeds;
  /// Range (highest - lowest) of the beat-filtered heading over the run so far, degrees.
  double heading_range_deg = 0.0;
  /// The energy budget since the start (EnergyTerm order; mass x length^2 / s^2). Per beat over
  /// the gait's window: gait.ledger_per_beat.
  Ledger energy{};
  bool energy_audited = true;  ///< False when the swimmer ran with its energy audit off.
};

/// One fish in a world.
class Swimmer {
 public:
  /// A run whose beat-filtered heading spans less than this from lowest to highest is straight
  /// and has no turn radius, degrees. The body's sway curves even a straight path
  /// (lighthill_cruise.yaml's smallest circumradius reads 25 body lengths), so the radius alone
  /// cannot tell a turn. The shipped runs without a turn command span 1.4-4.3 degrees
  /// (lighthill_glide.yaml the most) except tu_glide.yaml, whose coasting fish drifts 11 degrees
  /// off course and so has a radius; the shipped turns span at least 45.
  static constexpr double kStraightRangeDeg = 10.0;

  /// A fish of `model` starting in `initial`, driven by `controller` on `schedule`; dt is the
  /// world's step (s), for the meters' bins.
  Swimmer(std::shared_ptr<const sim::FishModel> model, const sim::ControllerParams& controller,
          std::vector<sim::ScheduleEntry> schedule, sim::FishState initial, double dt);

  /// One step of length params.dt: the controller's command for the heading now, the fins'
  /// balance (when on), sim::Step, then the heading and the meters. On failure the state is
  /// unchanged and the status says why.
  sim::StepStatus Advance(const sim::StepParams& params);

  const sim::FishModel& model() const { return *model_; }  ///< The body.
  /// The shared body.
  const std::shared_ptr<const sim::FishModel>& shared_model() const { return model_; }
  const sim::FishState& state() const { return state_; }  ///< Its state now.
  double dt() const { return dt_; }                       ///< The world's step it was made for, s.
  sim::MotorController& controller() { return controller_; }              ///< Its controller.
  const sim::MotorController& controller() const { return controller_; }  ///< Its controller.
  /// The action of the last step (glide before the first).
  sim::Action last_action() const { return last_action_; }
  /// The muscle command of the last step (the activations before the first).
  const sim::MuscleCommand& last_command() const { return last_command_; }
  double yaw() const { return yaw_; }    ///< Unwrapped heading now, radians, left positive.
  double yaw0() const { return yaw0_; }  ///< Initial heading, radians.
  /// Beat-filtered heading now, radians (unwrapped, left positive): the mean heading over the
  /// last whole tail beat's length (1 s before the second beat boundary), from 10 ms bins, so it
  /// lags the body by about half a beat and does not sway with it.
  double beat_heading() const;
  /// Centre of mass where it started, length units.
  const sim::Vec3& start_com() const { return start_com_; }
  /// The energy budget since the start: every step's sim::AccountStepEnergy added up
  /// (EnergyTerm order), mass x length^2 / s^2.
  const Ledger& energy() const { return energy_; }

  /// Starts again from `initial` (any pose, e.g. a tilted one): a fresh controller on the same
  /// parameters and schedule, the heading and the meters measured from `initial`.
  void Reset(sim::FishState initial);

  /// The summary figures so far (O(1): from the meters).
  FishFigures Figures() const;
  /// Whether Advance keeps the energy budget (on by default; the account repeats part of the
  /// step's work, 1.3-1.5x per fish-step in a loaded measurement, so `fishsim bench` turns it
  /// off to time the step alone).
  bool energy_audit() const { return energy_audit_; }
  /// Turns the energy budget on or off; off, Figures().energy stays as it was.
  void SetEnergyAudit(bool on) { energy_audit_ = on; }

  /// Raw muscle activations to apply from the next step on instead of the controller's (the
  /// Python API's direct drive), each in [0, 1]; none (the default) = the controller's command.
  /// The controller still runs every step (its clock, schedule and turns move on), only its
  /// command is not used. Not part of a Snapshot.
  void SetActivations(std::optional<sim::MuscleCommand> activations) { activations_ = activations; }
  /// The raw activations in use, if any.
  const std::optional<sim::MuscleCommand>& activations() const { return activations_; }

  /// Everything that changes as it runs (state, controller, heading, meters), for checkpoints.
  struct Snapshot {
    sim::FishState state;                           ///< The fish.
    sim::ControllerState controller;                ///< Its controller, schedule position included.
    double yaw_prev = 0, yaw = 0;                   ///< Heading unwrapping, radians.
    sim::Action last_action = sim::Action::kGlide;  ///< Action of the last step.
    sim::MuscleCommand last_command;                ///< Command of the last step.
    std::vector<double> meters;                     ///< The meters' packed state.
  };
  /// The running state.
  Snapshot Save() const;
  /// Whether Restore(s) would succeed: the snapshot's sizes fit this swimmer's body and meters.
  bool Fits(const Snapshot& s) const;
  /// Continues from a Save() of a swimmer with the same body, controller and schedule; false
  /// when the snapshot does not fit (wrong sizes), and then nothing changed.
  bool Restore(const Snapshot& s);

 private:
  std::shared_ptr<const sim::FishModel> model_;
  sim::ControllerParams params_;              // as given, for Reset
  std::vector<sim::ScheduleEntry> schedule_;  // as given, for Reset
  double dt_;
  sim::MotorController controller_;
  sim::FishState state_;
  // state_'s body frame, kept with it (the next step's speed hold and fins read it).
  sim::BodyFrame frame_;
  sim::Workspace ws_;
  sim::FishState before_;  // the state before the step, for its energy account
  sim::EnergyScratch energy_scratch_;
  Ledger energy_{};
  bool energy_audit_ = true;
  std::optional<sim::MuscleCommand> activations_;  // raw drive instead of the controller's
  double yaw_prev_ = 0, yaw_ = 0, yaw0_ = 0;
  sim::Action last_action_ = sim::Action::kGlide;
  sim::MuscleCommand last_command_;
  sim::Vec3 start_com_;
  // Phases of the beat counter (BeatCounter::Phase) at a turn's start and end, and the speed
  // during it.
  struct TurnBeats {
    double start = 0.0, end = 0.0;
    bool ended = false;
    TurnSpeedMeter speed;
  };
  // Starts and ends the turns' beat tallies the controller's last update began and ended.
  void TallyTurnBeats();
  struct Meters;
  Meters UnpackMeters(const std::vector<double>& v) const;

  // The body wave's stations: their indices in model().stations (set by the initialiser of
  // wave_stations_, so declared before it) and rest distances behind the nose.
  std::array<int, kMaxWaveStations> wave_ids_{};
  WaveStations wave_stations_;
  BeatMeter beats_;
  TurnRadiusMeter radius_;
  RecentPath recent_;
  BeatCounter tail_beats_;                  // every beat of the run, whatever the action
  std::vector<TurnBeats> turn_beats_;       // one per controller turn, same order
  size_t first_open_turn_ = 0;              // turns before this one have ended
  double heading_lo_ = 0, heading_hi_ = 0;  // range of beat_heading(), radians
};

/// The initial state of a swimmer of `model`: the rest pose turned by heading_deg about the
/// vertical through its centre of mass (left positive), then moved so the centre of mass is at
/// position; untouched when heading_deg is 0 and there is no position.
sim::FishState PlacedState(const sim::FishModel& model, const config::SwimmerDef& swimmer);

}  // namespace fish::world
