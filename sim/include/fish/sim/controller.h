#pragma once
/// \file
/// Motor controllers (docs/model.md section d): swim, turn left/right and glide, driven by a timed
/// schedule. The controller turns time, its parameters and the observed heading into a
/// MuscleCommand for Step; it holds only the little state a rhythm and a feedback loop need
/// (the swim phase, the current activations, the action in progress).

#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "fish/sim/activation_cycle.h"
#include "fish/sim/fish_def.h"
#include "fish/sim/metrics.h"
#include "fish/sim/model.h"
#include "fish/sim/muscle.h"
#include "fish/sim/pectoral_fin.h"
#include "fish/sim/state.h"

namespace fish::sim {

/// What the fish is told to do.
enum class Action {
  kSwim,   ///< Swim at a speed command, holding the heading.
  kTurn,   ///< Turn by an angle, then resume.
  kGlide,  ///< Relax every muscle.
  /// A fast-start (C-start; Domenici & Blake 1997, J. Exp. Biol. 200:1165): stage 1 contracts
  /// every segment on one side at once (the body bends into a C), stage 2 every segment on the
  /// other (the return stroke), then the fish resumes what it was doing on its new heading.
  kCStart,
  /// Play the learned cycle (ControllerParams::cycle; Grzeszczuk & Terzopoulos 1995): every
  /// group follows its free-form periodic activation, open loop (no heading hold).
  kCycle,
};
/// "swim", "turn", "glide", "c_start" or "cycle".
const char* ActionName(Action a);

/// One timed command of a schedule.
struct ScheduleEntry {
  double at_s = 0.0;              ///< Start time, s; schedules are in non-decreasing time order.
  Action action = Action::kSwim;  ///< What to do.
  double speed = 0.6;             ///< Swim speed command in [0, 1] (swim only).
  Side direction = Side::kLeft;   ///< Turn side (turn and c_start).
  double angle_deg = 90.0;        ///< Heading change to make, degrees in (0, 360] (turn only).
};

/// One point of the swim map: a speed command and the drive it gets.
struct SwimMapPoint {
  double speed = 0.0;         ///< Speed command in [0, 1].
  double frequency_hz = 1.0;  ///< Drive (tail-beat) frequency, Hz; > 0.
  double depth = 0.0;         ///< Peak activation of the swim segments, [0, 1].
  /// Lag of the back segment behind the middle one at this command, degrees in [-360, 360];
  /// NaN (the default) stands for ControllerParams::phase_lag_deg. Interpolated like the others.
  double phase_lag_deg = std::numeric_limits<double>::quiet_NaN();
};

/// One point of the speed hold's map: a speed command and the steady speed it should give.
struct SpeedTarget {
  double speed = 0.0;     ///< Speed command in [0, 1].
  double bl_per_s = 0.0;  ///< Steady swimming speed the command stands for, body lengths / s.
};

/// Gains of the pectoral-fin balance controller (docs/model.md section g), set from the scenario's
/// `fins` block. Angles in radians; a gain of 1 turns one radian of error into one radian of fin
/// angle.
struct BalanceParams {
  /// Differential angle per radian of roll, rad/rad (>= 0; section g: k_p = 1).
  double roll_gain = 1.0;
  /// Differential angle per rad/s of roll rate, s (>= 0; section g: k_d = 0.2).
  double roll_rate_gain_s = 0.2;
  /// Common (pitch-hold) angle per radian of pitch error, rad/rad (>= 0; section g gives no
  /// figure: 4, measured, rights a fish pitched 5 degrees to under 0.6 degrees within 5 s at
  /// command 0.3, where 1 still leaves 7 degrees; docs/model.md section g).
  double pitch_gain = 4.0;
  /// Common angle per rad/s of pitch rate, s (>= 0).
  double pitch_rate_gain_s = 0.2;
  /// Largest fin angle either way, degrees in [0, 45] (section g's range).
  double max_angle_deg = 45.0;
};

/// The balance controller (docs/model.md section g), used in every action. With roll positive
/// when the right side is down and pitch positive nose-up (metrics.h), the fins get
///   d = roll_gain roll + roll_rate_gain_s roll_rate            (differential, phi_R - phi_L),
///   c = -(pitch_gain pitch + pitch_rate_gain_s pitch_rate)     (common, holding pitch 0),
///   phi_L = clamp(c - d / 2), phi_R = clamp(c + d / 2)          (to +-max_angle_deg).
/// A fin with its leading edge up lifts while the fish swims forward: more lift on the low side
/// rights a rolled fish, and since the fins are ahead of the centre of mass, a common angle
/// down pitches the nose down. Section g writes phi_L - phi_R = k_p roll + k_d roll-rate, with
/// roll of the opposite sign (left side down positive); this is the same restoring law.
/// Angles and rates in radians and rad/s.
FinCommand BalanceFins(const BalanceParams& gains, double pitch, double roll, double pitch_rate,
                       double roll_rate);

/// Controller parameters (all plain data, set from YAML). Defaults suit the shipped tu fish.
struct ControllerParams {
  /// Speed command -> (frequency, depth and, where the points give one, the swim wave's lag),
  /// linearly interpolated; speeds strictly increasing, covering [0, 1].
  std::vector<SwimMapPoint> swim_map{{0.0, 1.2, 0.0}, {1.0, 2.0, 1.0}};
  /// Lag of the back segment behind the middle one, degrees: of the turn wave, and of the swim
  /// wave where the swim map's points give no lag of their own.
  double phase_lag_deg = 90.0;
  /// Largest change of any activation per second, 1/s (> 0): keeps every rest length continuous
  /// through action changes.
  double slew_per_s = 20.0;
  /// Heading hold while swimming: front-segment bend per degree of heading error, 1/deg (>= 0).
  double heading_gain_per_deg = 0.2;
  double heading_max = 0.5;  ///< Largest heading-hold activation, [0, 1].
  /// The head sways with every tail beat, so the heading hold acts on the heading low-pass
  /// filtered with this time constant, s (> 0; about one tail beat).
  double heading_filter_s = 0.6;
  /// Turn: the turn side of every segment contracts rhythmically at turn_frequency_hz (front
  /// and middle in phase, the back lagging by phase_lag_deg) while the other side relaxes: a
  /// one-sided swimming wave. Under Tu's face law a held bend turns the fish only about 30
  /// degrees and a bend-and-release stroke a few, while this wave keeps turning it (about 8
  /// degrees/s for the tu fish; docs/gait.md). Its depth is turn_gain_per_deg x the degrees still
  /// to turn (1/deg, > 0), capped at turn_depth in [0, 1].
  double turn_gain_per_deg = 0.3;
  double turn_depth = 1.0;
  double turn_frequency_hz = 2.0;  ///< Rhythm of the turn wave, Hz; > 0.
  /// Held bend of the turn: when > 0 the front and middle segments stop beating and hold their
  /// turn side contracted at turn_bend x the turn depth ([0, 1]; 0 = the one-sided wave above
  /// in all three segments). Under Lighthill's reactive water the bent body, pushed on by the
  /// beating tail, turns on a radius of about 1.5 body lengths (docs/gait.md, Lighthill turns).
  double turn_bend = 0.0;
  /// Bias of the back segment's turn wave: its turn side's activation is the turn depth x
  /// (turn_tail_bias + the one-sided wave), at most 1 ([0, 1]; 0 = the plain wave): the tail
  /// beats while held bent toward the turn. With turn_tail_swing > 0 it is the centre of the
  /// two-sided beat below instead.
  double turn_tail_bias = 0.0;
  /// Swing of the back segment's turn wave to both sides, in activation units (>= 0, at most 4;
  /// 0 = off, the one-sided wave above): when > 0 the back segment's signed activation, turn
  /// side positive, is the turn depth x (turn_tail_bias + turn_tail_swing x sin(wave phase)),
  /// its positive part contracting the turn side and its negative part the other side, each at
  /// most 1 (slew_per_s turns a large swing into ramps from one side to the other). The tail
  /// then sweeps across the body's axis while held bent toward the turn, and under Lighthill's
  /// reactive water its thrust grows with the square of its lateral speed, so the fish keeps
  /// its speed through the held bend instead of slowing in it (docs/gait.md, Lighthill turns).
  double turn_tail_swing = 0.0;
  double turn_tolerance_deg = 3.0;  ///< A turn ends when this close to its target, degrees.
  /// A turn also ends early when the heading rate would reach the target within this time, s.
  double turn_lead_s = 0.0;
  double turn_timeout_s = 30.0;  ///< A turn that has not finished by then ends anyway, s.
  /// Onset of a turn: its depth rises linearly from 0 to full over this time from the turn's
  /// start, s (>= 0; 0 = at once, within the slew limit). A fish eases into a routine turn; a
  /// bend at full depth within a few tens of milliseconds is a fast-start's first stroke and
  /// throws the fish forward by 10-30 % (docs/water.md, Calibration).
  double turn_ramp_s = 0.0;
  /// C-start: duration of stage 1, every segment of the turn side contracted, s; > 0.
  double cstart_stage1_s = 0.1;
  /// C-start: duration of stage 2, every segment of the other side contracted, s; >= 0.
  double cstart_stage2_s = 0.1;
  /// C-start: activation of the contracted side in stage 1, (0, 1].
  double cstart_depth = 1.0;
  /// C-start: activation of the other side in stage 2 (the return stroke) as a fraction of
  /// cstart_depth, [0, 1]. A weaker return stroke than the bend keeps more of stage 1's turn
  /// (docs/water.md, C-start).
  double cstart_return_fraction = 1.0;
  /// Speed hold (off when speed_hold_gain is 0, the default: the swim map then drives the fish
  /// open loop). A swimming fish feels its speed through the water and beats harder while it is
  /// slower than it means to be, as an accelerating fish does (bluegill sustain an acceleration
  /// over several beats by raising tail-beat amplitude and frequency; Wise, Schwalbe & Tytell
  /// 2018, J. Exp. Biol. 221:jeb190892; docs/water.md, Start). The swim map is then read at the
  /// command
  ///   c' = clamp(c + speed_hold_gain (U*(c) - U), 0, 1),
  /// with U*(c) the speed that command stands for (speed_targets, linear between points) and U
  /// the fish's forward speed low-pass filtered over speed_hold_filter_s. At the steady speed
  /// U*(c) the drive is the swim map's own; a slower fish gets more, a faster one less.
  /// Command per (body length / s) of speed error, >= 0.
  double speed_hold_gain = 0.0;
  /// Time constant of the speed the hold acts on, s (> 0; about half a cruising beat: it
  /// smooths the speed's ripple at twice the beat frequency, and a longer lag overshoots: 0.5 s
  /// at gain 0.5 overshoots the cruise by 5 %; docs/water.md, Start).
  double speed_hold_filter_s = 0.25;
  /// Command -> steady speed U*, linearly interpolated; commands strictly increasing from 0 to
  /// 1 (needed when speed_hold_gain > 0; measure it with fishsim gait-table).
  std::vector<SpeedTarget> speed_targets;
  /// Pectoral-fin balance gains (used only when the scenario's fins are on).
  BalanceParams balance;
  /// The learned cycle the cycle action plays (not defined() unless the scenario writes
  /// controller.cycle; a schedule with a cycle entry needs it). Its phase runs on from where it
  /// was whenever the action starts again, as the swim's does.
  ActivationCycle cycle;
};

/// The outcome of one turn command. Headings are changes from the filtered heading at the turn's
/// start (ControllerState::turn_start_yaw), left positive.
struct TurnRecord {
  double start_s = 0.0;      ///< When it began, s.
  double end_s = 0.0;        ///< When the controller released it, s (valid once ended).
  bool ended = false;        ///< Released (or cut short by the next command).
  double commanded_deg = 0;  ///< Signed command, left positive, degrees.
  /// Signed heading change when the turn ended (frozen then), degrees: the heading (yaw) the
  /// release criterion saw at end_s; while the turn runs, the heading now.
  double achieved_deg = 0;
  bool timed_out = false;  ///< Ended by turn_timeout_s.
  /// Cut short: the next schedule entry (or Command) started before the turn was released.
  bool interrupted = false;
  /// Signed change of the filtered heading (heading_filter_s) from the turn's start to the start
  /// of the next schedule entry after it (or now, while there is none), degrees: the heading the
  /// fish settled on under the heading hold.
  double settled_deg = 0;
  /// settled_deg is still being measured (no command has started since the turn).
  bool settling = true;
};

/// Everything a MotorController changes as it runs: with the parameters and the schedule, this
/// determines its future exactly (checkpointed by fishsim run).
struct ControllerState {
  std::uint64_t next = 0;          ///< Index of the next schedule entry to start.
  Action action = Action::kGlide;  ///< Action in progress.
  Action resume = Action::kGlide;  ///< What to return to after a turn or a C-start.
  double speed = 0.0;              ///< Current swim speed command.
  double phase = 0.0;              ///< Swim phase, radians.
  double heading_ref = 0.0;        ///< Heading to hold while swimming, radians.
  double turn_target = 0.0;        ///< Heading a turn aims for, radians.
  double turn_sign = 1.0;          ///< +1 left, -1 right.
  double turn_start_yaw = 0.0;     ///< Filtered heading when the turn began, radians.
  double prev_yaw = 0.0;           ///< Heading at the previous update, radians.
  double filtered_yaw = 0.0;       ///< Low-passed heading for the hold, radians.
  bool started = false;            ///< Update has run at least once.
  double turn_phase = 0.0;         ///< Phase of the turn wave, radians.
  double cstart_start_s = 0.0;     ///< When the C-start in progress began, s.
  /// Forward speed low-pass filtered over speed_hold_filter_s, body lengths / s.
  double filtered_speed = 0.0;
  double cycle_phase = 0.0;       ///< Phase of the learned cycle, cycles in [0, 1).
  MuscleCommand current;          ///< Slew-limited output.
  std::vector<TurnRecord> turns;  ///< Every turn so far.
};

/// Runs a schedule. Update() is called once per step, before Step, with the time at the start
/// of the step and the heading (yaw, radians, unwrapped, left positive) and forward speed
/// observed then.
class MotorController {
 public:
  /// params and schedule must already be valid (the scenario loader checks them).
  MotorController(ControllerParams params, std::vector<ScheduleEntry> schedule);

  /// The command for the step starting at t (s), of length dt (s), for a fish heading yaw_rad
  /// and swimming forward at speed_bl_per_s (body lengths / s; read only by the speed hold).
  /// sample_at (in [0, 1)) is where in the step the rhythms (swim and turn waves, the learned
  /// cycle, a turn's onset) are read, as a fraction of dt: 0 at its start, for Tu's scheme;
  /// 0.5 at its midpoint, for the implicit midpoint (CommandSampleFraction), which is then
  /// second order in the command too. Their phases still advance by whole steps, so a run's
  /// rhythm does not depend on it.
  MuscleCommand Update(double t, double dt, double yaw_rad, double speed_bl_per_s,
                       double sample_at = 0.0);

  /// The fin angles for the step starting in this state: BalanceFins on the state's body-frame
  /// pitch, roll and their rates (BodyFrameAngularVelocity). Holds no state of its own, so it
  /// may be called in any action (section g: balance in every state).
  FinCommand Fins(const FishModel& model, const FishState& state) const;
  /// The same with the state's body frame already computed (ComputeBodyFrame(model, state)).
  FinCommand Fins(const FishModel& model, const FishState& state, const BodyFrame& frame) const;

  /// The action in progress (swim before the first entry).
  Action action() const { return s_.action; }
  /// Every turn so far, in order.
  const std::vector<TurnRecord>& turns() const { return s_.turns; }
  /// The running state (for checkpoints).
  const ControllerState& state() const { return s_; }
  /// Continues from a saved state (of a controller with the same parameters and schedule).
  void Restore(ControllerState state) { s_ = std::move(state); }
  /// The drive the swim map gives a speed command: frequency Hz, depth and phase lag in degrees
  /// (a point's own, or the shared phase_lag_deg where it has none), each linearly interpolated.
  SwimMapPoint SwimDrive(double speed) const;
  /// The steady speed a command stands for (speed_targets, linear), body lengths / s; 0 when
  /// there are no targets.
  double SpeedTargetAt(double speed) const;
  /// The command the swim map is read at now: the swim command, raised or lowered by the speed
  /// hold from the filtered speed (docs/water.md, Start).
  double DriveCommand() const;
  /// Starts a command now, at time t (s), as a schedule entry would (interactive control; the
  /// schedule's later entries still start at their times). e.at_s is ignored.
  void Command(const ScheduleEntry& e, double t) {
    Preempt(t);
    Begin(e, t);
  }
  /// The parameters in use.
  const ControllerParams& params() const { return params_; }
  /// Replaces the parameters (live tuning); p must be valid (as the scenario loader checks).
  void SetParams(ControllerParams p) { params_ = std::move(p); }

 private:
  void Begin(const ScheduleEntry& e, double t);
  // The last turn's headings at this update (achieved until released, settled until the next
  // command), from the heading yaw_rad observed now.
  void RecordTurnHeading(double yaw_rad);
  // A new command at t: cuts short a turn in progress (interrupted) and ends the last turn's
  // settling.
  void Preempt(double t);

  ControllerParams params_;
  std::vector<ScheduleEntry> schedule_;
  ControllerState s_;
};

}  // namespace fish::sim
