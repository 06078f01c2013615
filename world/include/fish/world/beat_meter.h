#pragma once
/// \file
/// Streaming gait figures of one fish (O(1) memory whatever the duration): tail beats found as
/// they happen, grouped into stretches of uninterrupted swimming, with the steady state of each
/// stretch detected from its beat-averaged speed. Nothing of the per-step history is kept.

#include <array>
#include <cstdint>
#include <vector>

#include "fish/sim/types.h"

namespace fish::world {

/// Number of running totals a sample carries through the beats (the energy budget's terms:
/// EnergyTerm in energy_meter.h).
inline constexpr int kLedgerSize = 12;
/// Running totals since the start (cumulative, e.g. the work of each energy term so far), which
/// the meter differences per beat: the beats' share of each, like the centre of mass's chord.
using Ledger = std::array<double, kLedgerSize>;

/// Most backbone stations the body wave is measured at (Tu's fish has 5: rings 2-5 and the tail
/// edge); a body with more is measured at this many of them, spread evenly, both ends kept.
inline constexpr int kMaxWaveStations = 16;

/// Where the body wave's stations are in one sample: each station's centroid minus the centre
/// of mass, world frame, length units, head to tail.
struct WaveSample {
  int count = 0;  ///< Stations, 0..kMaxWaveStations (0: the wave is not measured).
  std::array<sim::Vec3, kMaxWaveStations> offset{};  ///< Station minus centre of mass.
};

/// The body wave's stations along the body: each station's rest distance behind the nose
/// (along the body axis, length units), head to tail, as WaveSample orders them.
struct WaveStations {
  int count = 0;                                    ///< Stations, 0..kMaxWaveStations.
  std::array<double, kMaxWaveStations> distance{};  ///< Behind the nose at rest, length units.
};

/// Sums over beats of each wave station's lateral displacement y (across the swimming
/// direction, length units) against the beat's phase theta (radians, 0 at the beat's start, 2 pi
/// after one predicted period): n, sum cos theta, sum sin theta, and per station sum y,
/// sum y cos theta, sum y sin theta; a discrete Fourier projection at the beat frequency locked
/// to the tail's beats, so that beats of slightly different length add up in phase.
struct WaveSums {
  double n = 0, cos_sum = 0, sin_sum = 0;  ///< Samples and the sums of cos, sin of theta.
  std::array<double, kMaxWaveStations> y{}, y_cos{}, y_sin{};  ///< Per station, length units.
  /// Adds a sample at phase theta (radians) of the stations' lateral displacements y[0..count).
  void Add(double theta, const std::array<double, kMaxWaveStations>& lateral, int count);
  /// Adds another beat's (or window's) sums.
  void Merge(const WaveSums& other);
  /// Phase lag of station k's displacement about its mean behind the beat's start, radians in
  /// (-pi, pi]: atan2 of its projections on sin and cos theta.
  double Phase(int k) const;
};

/// What the meter sees of a fish after each step.
struct GaitSample {
  double t = 0.0;                     ///< Time, s.
  bool swimming = false;              ///< The controller's action for the step was swim or cycle.
  double tail_offset = 0.0;           ///< Lateral tail-tip offset from the body axis, length units.
  sim::Vec3 com = sim::Vec3::Zero();  ///< Centre of mass, length units.
  sim::Vec3 tail_tip = sim::Vec3::Zero();  ///< Tail tip in the world, length units.
  double yaw = 0.0;                        ///< Unwrapped heading, radians, left positive.
  Ledger ledger{};                         ///< Running totals after the step (any units).
  /// The body wave's stations (the meter measures the slip when it has at least 2); not kept
  /// by BeatMeter::Pack (only the sample in progress reads them).
  WaveSample wave;
};

/// One tail beat: from an upward crossing of the tail's lateral offset through the level midway
/// between its last peak and trough to the next such crossing (times and positions interpolated
/// linearly between the samples on either side of the crossing). Peaks and troughs are the
/// offset's turning points, each confirmed once the offset has moved back from it by the
/// hysteresis (BeatMeter::kHysteresis of the swing in progress, from the last trough up or the
/// last peak down, at least the meter's min_hysteresis); a trough arms the next crossing, so each
/// swing is counted once.
struct Beat {
  double t0 = 0.0, t1 = 0.0;  ///< Start and end, s.
  double x0 = 0.0, z0 = 0.0;  ///< Centre of mass at the start (horizontal), length units.
  double x1 = 0.0, z1 = 0.0;  ///< Centre of mass at the end, length units.
  double peak_to_peak = 0.0;  ///< Max - min of the lateral offset (body frame), length units.
  /// Max - min of the tail tip's world position across the mean swimming direction (the
  /// previous beat's displacement, or the heading at the beat's start for a stretch's first
  /// beat), length units: the wake width of Taylor, Nudds & Thomas (2003).
  double excursion = 0.0;
  Ledger ledger0{}, ledger1{};  ///< Running totals at the start and the end (interpolated).
  /// The body wave over the beat, its phase from the previous beat's length (empty for a
  /// stretch's first beat, which has none).
  WaveSums wave;
  /// Beat-averaged horizontal speed of the centre of mass, length units / s.
  double Speed() const;
};

/// The turning points of the tail's lateral offset and the upward crossings they arm (the beat
/// boundaries of Beat): a peak (trough) is confirmed once the offset has come back from it by
/// the hysteresis, kHysteresis of the swing in progress and at least min_hysteresis; each
/// confirmed trough after a peak sets the level midway between them and arms one crossing. A
/// swing that turns back below the armed level (the offset's mean fell by more than half a
/// swing) still counts: its crossing is reported, late, at the sample that confirms its peak.
class TurningPoints {
 public:
  /// Hysteresis of the turning points, as a fraction of the swing in progress.
  static constexpr double kHysteresis = 0.25;

  /// min_hysteresis: the smallest move of the offset that confirms a turning point, length
  /// units (>= 0; wiggles smaller than this are not beats).
  explicit TurningPoints(double min_hysteresis) : min_hysteresis_(min_hysteresis) {}
  /// Starts afresh at offset x (length units): no turning point seen, nothing armed.
  void Reset(double x);
  /// Feeds the next offset x, length units.
  void Track(double x);
  /// Whether the offset crossed the armed level upward from prev to x (length units, the offset
  /// before and the one just tracked); if so, disarms it and sets u to the fraction of the way
  /// from prev to x where it crossed, in (0, 1].
  bool CrossedUp(double prev, double x, double& u);

  /// State for checkpoints (see BeatMeter::Pack).
  void Pack(std::vector<double>& v) const;
  /// Restores a Pack()ed state; false when the numbers do not fit.
  bool Unpack(const std::vector<double>& v, size_t& pos);

 private:
  double min_hysteresis_;
  // Seeking a peak (rising) or a trough, the extreme so far, the last turns.
  bool rising_ = false;
  double extreme_ = 0.0, peak_ = 0.0, trough_ = 0.0;
  bool have_peak_ = false;
  double level_ = 0.0;   // crossing level: midway between the last peak and trough
  bool armed_ = false;   // a trough since the last crossing
  bool missed_ = false;  // armed, and a peak confirmed below the level: cross at the next call
};

/// Counts the tail's beats over a whole run, whatever the action (swim, turn or glide), with
/// TurningPoints: a beat ends at each armed upward crossing (times interpolated linearly
/// between samples). Phase(t) reads the count as a continuous number, so the beats between two
/// moments (a turn's start and end) include the parts of the beats cut at either end.
class BeatCounter {
 public:
  /// min_hysteresis: as TurningPoints, length units (>= 0).
  explicit BeatCounter(double min_hysteresis) : points_(min_hysteresis) {}
  /// Feeds the tail's lateral offset (length units) after a step at time t (s, increasing).
  void Observe(double t, double tail_offset);
  /// Upward crossings so far.
  std::int64_t crossings() const { return crossings_; }
  /// Length of the last whole beat (between the last two crossings), s; 0 before two.
  double last_period_s() const { return period_s_; }
  /// Beats at time t (s, not before the last crossing): the crossings so far plus the fraction
  /// of the beat in progress, (t - last crossing) / last_period_s() capped at 1 (0 without a
  /// whole beat yet).
  double Phase(double t) const;

  /// State for checkpoints (see BeatMeter::Pack).
  void Pack(std::vector<double>& v) const;
  /// Restores a Pack()ed state; false when the numbers do not fit.
  bool Unpack(const std::vector<double>& v, size_t& pos);

 private:
  TurningPoints points_;
  bool started_ = false;
  double prev_t_ = 0.0, prev_x_ = 0.0;  // the sample before
  std::int64_t crossings_ = 0;
  double last_cross_s_ = 0.0, period_s_ = 0.0;
};

/// Gait figures of one stretch of swimming.
struct StretchFigures {
  double start_s = 0.0, end_s = 0.0;  ///< The stretch, s (first and last swimming sample).
  std::int64_t samples = 0;           ///< Swimming samples in it.
  bool steady = false;  ///< A steady state was detected (otherwise the figures are transient).
  int beats = 0;        ///< Whole beats in the window below.
  double window_start_s = 0.0, window_end_s = 0.0;  ///< The beats the figures average, s.
  double speed = 0.0;         ///< Chord speed of the centre of mass over the window, length/s.
  double frequency_hz = 0.0;  ///< beats / window length, Hz.
  double peak_to_peak = 0.0;  ///< Mean body-frame tail offset peak to peak, length units.
  double excursion = 0.0;     ///< Mean world-frame tail excursion, length units.
  /// Each running total's change over the window / beats: its mean per beat (the ledger's units).
  Ledger ledger_per_beat{};
  /// Speed of the body wave over the window, length units / s: from the first wave station to
  /// the last, their distance along the body over the time the wave takes, the phase between
  /// them (unwrapped station to station) / (2 pi frequency_hz); 0 when not measured (not steady,
  /// fewer than 2 stations, no wave samples, or a wave that does not run tailward).
  double wave_speed = 0.0;
};

/// Finds beats and stretches in a stream of samples and keeps the figures of the longest
/// stretch (the first of equal ones). A stretch's steady window starts at the first of three
/// consecutive beats whose beat-averaged speeds differ by less than kSteadyChange of the later
/// one, beat to beat, and runs to the stretch's end; a stretch that never settles reports its
/// last kTransientBeats beats with steady = false.
class BeatMeter {
 public:
  /// Relative change of the beat-averaged speed per beat below which the speed is settled.
  static constexpr double kSteadyChange = 0.01;
  /// Beats a stretch that never settles reports.
  static constexpr int kTransientBeats = 5;
  /// Hysteresis of the turning points, as a fraction of the swing in progress.
  static constexpr double kHysteresis = TurningPoints::kHysteresis;

  /// min_hysteresis: the smallest move of the offset that confirms a turning point, length
  /// units (>= 0; wiggles smaller than this are not beats).
  /// stations: where the body wave is measured (none: no wave speed).
  explicit BeatMeter(double min_hysteresis = 0.0, const WaveStations& stations = {})
      : points_(min_hysteresis), stations_(stations) {}

  /// Feeds the sample after a step (times strictly increasing).
  void Observe(const GaitSample& s);
  /// The figures of the longest stretch so far (the stretch in progress counted as if it ended
  /// now); beats 0 and the gait figures 0 when it holds no whole beat (start_s, end_s and
  /// samples still say where it was).
  StretchFigures Longest() const;

  /// The meter's state as numbers (for checkpoints); Unpack(Pack()) restores it exactly.
  std::vector<double> Pack() const;
  /// Restores a Pack()ed state; false when the numbers do not fit.
  bool Unpack(const std::vector<double>& v, size_t& pos);

 private:
  void CloseBeat(double tc, const sim::Vec3& com_c, const Ledger& ledger_c);
  void OpenBeat(const GaitSample& s, double tc, const sim::Vec3& com_c, const Ledger& ledger_c);
  void StartStretch(const GaitSample& s);
  void EndStretch();
  StretchFigures CurrentFigures() const;
  double WaveSpeed(double frequency_hz) const;
  void AddWave(const GaitSample& s);

  // The sample before, for interpolating crossings.
  GaitSample prev_;
  // The stretch in progress.
  bool in_stretch_ = false;
  double stretch_start_s_ = 0.0, stretch_last_s_ = 0.0;
  std::int64_t stretch_samples_ = 0;
  // Turning points of the offset and the crossings they arm.
  TurningPoints points_;
  // The beat in progress (since the last upward crossing).
  bool in_beat_ = false;
  Beat open_;
  double open_min_ = 0, open_max_ = 0;
  double open_emin_ = 0, open_emax_ = 0, open_nx_ = 0, open_nz_ = 0;
  double open_period_ = 0;  // the previous beat's length, s, for the wave's phase (0: none)
  WaveStations stations_;
  // The stretch's recent whole beats (newest last) and its steady window.
  std::array<Beat, kTransientBeats> recent_{};
  int recent_count_ = 0;
  bool steady_ = false;
  Beat window_first_;  // first beat of the steady window
  Beat window_last_;   // last beat of the steady window so far
  int window_beats_ = 0;
  double window_p2p_sum_ = 0, window_exc_sum_ = 0;
  WaveSums window_wave_;  // the steady window's beats' wave sums
  // The longest finished stretch.
  StretchFigures best_;
  bool have_best_ = false;
};

}  // namespace fish::world
