#include "fish/world/beat_meter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pack.h"

namespace fish::world {
namespace {

using internal::Packer;
using internal::Unpacker;

void PackLedger(Packer& p, const Ledger& l) {
  for (double v : l) p << v;
}
void UnpackLedger(Unpacker& u, Ledger& l) {
  for (double& v : l) u >> v;
}
void PackWave(Packer& p, const WaveSums& w) {
  p << w.n << w.cos_sum << w.sin_sum;
  for (size_t k = 0; k < w.y.size(); ++k) p << w.y[k] << w.y_cos[k] << w.y_sin[k];
}
void UnpackWave(Unpacker& u, WaveSums& w) {
  u >> w.n >> w.cos_sum >> w.sin_sum;
  for (size_t k = 0; k < w.y.size(); ++k) u >> w.y[k] >> w.y_cos[k] >> w.y_sin[k];
}
void PackBeat(Packer& p, const Beat& b) {
  p << b.t0 << b.t1 << b.x0 << b.z0 << b.x1 << b.z1 << b.peak_to_peak << b.excursion;
  PackLedger(p, b.ledger0);
  PackLedger(p, b.ledger1);
  PackWave(p, b.wave);
}
void UnpackBeat(Unpacker& u, Beat& b) {
  u >> b.t0 >> b.t1 >> b.x0 >> b.z0 >> b.x1 >> b.z1 >> b.peak_to_peak >> b.excursion;
  UnpackLedger(u, b.ledger0);
  UnpackLedger(u, b.ledger1);
  UnpackWave(u, b.wave);
}
void PackSample(Packer& p, const GaitSample& s) {
  p << s.t << s.swimming << s.tail_offset << s.com << s.tail_tip << s.yaw;
  PackLedger(p, s.ledger);
}
void UnpackSample(Unpacker& u, GaitSample& s) {
  u >> s.t >> s.swimming >> s.tail_offset >> s.com >> s.tail_tip >> s.yaw;
  UnpackLedger(u, s.ledger);
}
void PackFigures(Packer& p, const StretchFigures& f) {
  p << f.start_s << f.end_s << f.samples << f.steady << f.beats << f.window_start_s
    << f.window_end_s << f.speed << f.frequency_hz << f.peak_to_peak << f.excursion;
  PackLedger(p, f.ledger_per_beat);
  p << f.wave_speed;
}
void UnpackFigures(Unpacker& u, StretchFigures& f) {
  u >> f.start_s >> f.end_s >> f.samples >> f.steady >> f.beats >> f.window_start_s >>
      f.window_end_s >> f.speed >> f.frequency_hz >> f.peak_to_peak >> f.excursion;
  UnpackLedger(u, f.ledger_per_beat);
  u >> f.wave_speed;
}

// Figures over the beats first..last (in time order, count of them), with the given sums.
StretchFigures Average(const Beat& first, const Beat& last, int count, double p2p_sum,
                       double exc_sum) {
  StretchFigures f;
  f.beats = count;
  f.window_start_s = first.t0;
  f.window_end_s = last.t1;
  const double span = last.t1 - first.t0;
  f.speed = std::hypot(last.x1 - first.x0, last.z1 - first.z0) / span;
  f.frequency_hz = count / span;
  f.peak_to_peak = p2p_sum / count;
  f.excursion = exc_sum / count;
  for (size_t k = 0; k < f.ledger_per_beat.size(); ++k)
    f.ledger_per_beat[k] = (last.ledger1[k] - first.ledger0[k]) / count;
  return f;
}

// Settled: the later speed differs from the earlier by less than kSteadyChange of itself.
bool Settled(const Beat& earlier, const Beat& later) {
  const double u = later.Speed();
  return std::abs(u - earlier.Speed()) < BeatMeter::kSteadyChange * u;
}

}  // namespace

void WaveSums::Add(double theta, const std::array<double, kMaxWaveStations>& lateral, int count) {
  const double c = std::cos(theta), sn = std::sin(theta);
  n += 1;
  cos_sum += c;
  sin_sum += sn;
  for (size_t k = 0; k < static_cast<size_t>(count); ++k) {
    y[k] += lateral[k];
    y_cos[k] += lateral[k] * c;
    y_sin[k] += lateral[k] * sn;
  }
}

void WaveSums::Merge(const WaveSums& other) {
  n += other.n;
  cos_sum += other.cos_sum;
  sin_sum += other.sin_sum;
  for (size_t k = 0; k < y.size(); ++k) {
    y[k] += other.y[k];
    y_cos[k] += other.y_cos[k];
    y_sin[k] += other.y_sin[k];
  }
}

double WaveSums::Phase(int k) const {
  // The projections of y minus its mean: sum (y - mean) cos = sum y cos - mean sum cos.
  const auto i = static_cast<size_t>(k);
  const double mean = n > 0 ? y[i] / n : 0.0;
  return std::atan2(y_sin[i] - mean * sin_sum, y_cos[i] - mean * cos_sum);
}

double Beat::Speed() const { return std::hypot(x1 - x0, z1 - z0) / (t1 - t0); }

void TurningPoints::Reset(double x) {
  rising_ = false;
  extreme_ = peak_ = trough_ = x;
  have_peak_ = armed_ = missed_ = false;
  level_ = 0.0;
}

void TurningPoints::Track(double x) {
  // A peak (trough) is confirmed once the offset has come back from it by the hysteresis: a
  // quarter of the swing so far (from the last trough up, or the last peak down), at least
  // min_hysteresis. Measured on the swing in progress, it follows a beat that shrinks fast.
  if (rising_) {
    extreme_ = std::max(extreme_, x);
    if (x < extreme_ - std::max(min_hysteresis_, kHysteresis * (extreme_ - trough_))) {
      peak_ = extreme_;
      have_peak_ = true;
      rising_ = false;
      extreme_ = x;
      // Still armed: the swing rose and turned below the level set from the swing before (the
      // offset's mean moved down by more than half a swing, as when a turn biases the tail).
      // It was a whole swing all the same: its crossing is counted here, late.
      missed_ = armed_;
    }
    return;
  }
  extreme_ = std::min(extreme_, x);
  if (x > extreme_ + std::max(min_hysteresis_, kHysteresis * (peak_ - extreme_))) {
    trough_ = extreme_;
    rising_ = true;
    if (have_peak_) {
      level_ = 0.5 * (peak_ + trough_);
      armed_ = true;
    }
    extreme_ = x;
  }
}

bool TurningPoints::CrossedUp(double prev, double x, double& u) {
  if (armed_ && missed_) {
    armed_ = missed_ = false;
    u = 1.0;
    return true;
  }
  const double a = prev - level_, b = x - level_;
  if (!armed_ || !(a < 0 && b >= 0)) return false;
  armed_ = false;
  u = -a / (b - a);
  return true;
}

void TurningPoints::Pack(std::vector<double>& v) const {
  Packer p(v);
  p << rising_ << extreme_ << peak_ << trough_ << have_peak_ << level_ << armed_ << missed_;
}

bool TurningPoints::Unpack(const std::vector<double>& v, size_t& pos) {
  Unpacker u(v, pos);
  u >> rising_ >> extreme_ >> peak_ >> trough_ >> have_peak_ >> level_ >> armed_ >> missed_;
  return u.ok();
}

void BeatCounter::Observe(double t, double tail_offset) {
  double u = 0;
  if (!started_) {
    points_.Reset(tail_offset);
    started_ = true;
  } else {
    points_.Track(tail_offset);
    if (points_.CrossedUp(prev_x_, tail_offset, u)) {
      // A beat boundary between the last sample and this one.
      const double tc = prev_t_ + (t - prev_t_) * u;
      if (crossings_ > 0) period_s_ = tc - last_cross_s_;
      last_cross_s_ = tc;
      ++crossings_;
    }
  }
  prev_t_ = t;
  prev_x_ = tail_offset;
}

double BeatCounter::Phase(double t) const {
  if (!(period_s_ > 0)) return static_cast<double>(crossings_);
  return static_cast<double>(crossings_) + std::min(1.0, (t - last_cross_s_) / period_s_);
}

void BeatCounter::Pack(std::vector<double>& v) const {
  points_.Pack(v);
  Packer p(v);
  p << started_ << prev_t_ << prev_x_ << crossings_ << last_cross_s_ << period_s_;
}

bool BeatCounter::Unpack(const std::vector<double>& v, size_t& pos) {
  if (!points_.Unpack(v, pos)) return false;
  Unpacker u(v, pos);
  u >> started_ >> prev_t_ >> prev_x_ >> crossings_ >> last_cross_s_ >> period_s_;
  return u.ok();
}

void BeatMeter::Observe(const GaitSample& s) {
  if (!s.swimming) {
    if (in_stretch_) EndStretch();
  } else {
    if (!in_stretch_) StartStretch(s);
    ++stretch_samples_;
    stretch_last_s_ = s.t;
    // An upward crossing of the level (midway between the last peak and trough) between the
    // last sample and this one, counted once per swing: the trough before it arms it.
    points_.Track(s.tail_offset);
    double u = 0;
    if (stretch_samples_ > 1 && points_.CrossedUp(prev_.tail_offset, s.tail_offset, u)) {
      const double tc = prev_.t + (s.t - prev_.t) * u;
      const sim::Vec3 com_c = prev_.com + (s.com - prev_.com) * u;
      Ledger ledger_c;
      for (size_t k = 0; k < ledger_c.size(); ++k)
        ledger_c[k] = prev_.ledger[k] + (s.ledger[k] - prev_.ledger[k]) * u;
      if (in_beat_) CloseBeat(tc, com_c, ledger_c);
      OpenBeat(s, tc, com_c, ledger_c);
    } else if (in_beat_) {
      const double e = s.tail_tip.x() * open_nx_ + s.tail_tip.z() * open_nz_;
      open_min_ = std::min(open_min_, s.tail_offset);
      open_max_ = std::max(open_max_, s.tail_offset);
      open_emin_ = std::min(open_emin_, e);
      open_emax_ = std::max(open_emax_, e);
    }
    AddWave(s);
  }
  prev_ = s;
}

void BeatMeter::AddWave(const GaitSample& s) {
  // Each station's displacement across the direction swum (the excursion's), at the beat's
  // phase by the previous beat's length.
  const int count = std::min(s.wave.count, stations_.count);
  if (!in_beat_ || !(open_period_ > 0) || count < 2) return;
  std::array<double, kMaxWaveStations> lateral{};
  for (size_t k = 0; k < static_cast<size_t>(count); ++k)
    lateral[k] = s.wave.offset[k].x() * open_nx_ + s.wave.offset[k].z() * open_nz_;
  open_.wave.Add(2 * std::numbers::pi * (s.t - open_.t0) / open_period_, lateral, count);
}

double BeatMeter::WaveSpeed(double frequency_hz) const {
  // The phase from the first station to the last, unwrapped station to station.
  const int count = stations_.count;
  if (count < 2 || window_wave_.n <= 0) return 0.0;
  double lag = 0.0, prev = window_wave_.Phase(0);
  for (int k = 1; k < count; ++k) {
    const double p = window_wave_.Phase(k);
    lag += std::remainder(p - prev, 2 * std::numbers::pi);
    prev = p;
  }
  const auto last = static_cast<size_t>(count - 1);
  const double run = stations_.distance[last] - stations_.distance[0];
  if (!(lag > 0) || !(run > 0)) return 0.0;
  return run * 2 * std::numbers::pi * frequency_hz / lag;
}

void BeatMeter::OpenBeat(const GaitSample& s, double tc, const sim::Vec3& com_c,
                         const Ledger& ledger_c) {
  // A new beat starts with this sample; its excursion is measured across the direction swum in
  // the last beat (or the heading, for the stretch's first).
  in_beat_ = true;
  open_ = Beat{};
  open_.t0 = tc;
  open_.x0 = com_c.x();
  open_.z0 = com_c.z();
  open_.ledger0 = ledger_c;
  if (recent_count_ > 0) {
    const Beat& last = recent_[static_cast<size_t>(recent_count_ - 1)];
    const double dx = last.x1 - last.x0, dz = last.z1 - last.z0, n = std::hypot(dx, dz);
    open_nx_ = n > 0 ? -dz / n : 0.0;
    open_nz_ = n > 0 ? dx / n : 0.0;
    open_period_ = last.t1 - last.t0;
  } else {
    open_nx_ = std::sin(s.yaw);
    open_nz_ = std::cos(s.yaw);
    open_period_ = 0.0;
  }
  const double e = s.tail_tip.x() * open_nx_ + s.tail_tip.z() * open_nz_;
  open_min_ = open_max_ = s.tail_offset;
  open_emin_ = open_emax_ = e;
}

void BeatMeter::StartStretch(const GaitSample& s) {
  in_stretch_ = true;
  stretch_start_s_ = s.t;
  stretch_samples_ = 0;
  points_.Reset(s.tail_offset);
  in_beat_ = false;
  recent_count_ = 0;
  steady_ = false;
  window_beats_ = 0;
  window_p2p_sum_ = window_exc_sum_ = 0.0;
  window_wave_ = WaveSums{};
}

void BeatMeter::CloseBeat(double tc, const sim::Vec3& com_c, const Ledger& ledger_c) {
  Beat b = open_;
  b.t1 = tc;
  b.ledger1 = ledger_c;
  b.x1 = com_c.x();
  b.z1 = com_c.z();
  b.peak_to_peak = open_max_ - open_min_;
  b.excursion = open_emax_ - open_emin_;
  // The recent beats, newest last.
  if (recent_count_ == kTransientBeats) {
    std::rotate(recent_.begin(), recent_.begin() + 1, recent_.end());
    --recent_count_;
  }
  recent_[static_cast<size_t>(recent_count_++)] = b;
  if (steady_) {
    window_last_ = b;
    ++window_beats_;
    window_p2p_sum_ += b.peak_to_peak;
    window_exc_sum_ += b.excursion;
    window_wave_.Merge(b.wave);
    return;
  }
  // Steady once three consecutive beats have settled speeds; the window starts at the first.
  if (recent_count_ < 3) return;
  const Beat& b0 = recent_[static_cast<size_t>(recent_count_ - 3)];
  const Beat& b1 = recent_[static_cast<size_t>(recent_count_ - 2)];
  if (Settled(b0, b1) && Settled(b1, b)) {
    steady_ = true;
    window_first_ = b0;
    window_last_ = b;
    window_beats_ = 3;
    window_p2p_sum_ = b0.peak_to_peak + b1.peak_to_peak + b.peak_to_peak;
    window_exc_sum_ = b0.excursion + b1.excursion + b.excursion;
    window_wave_ = b0.wave;
    window_wave_.Merge(b1.wave);
    window_wave_.Merge(b.wave);
  }
}

StretchFigures BeatMeter::CurrentFigures() const {
  StretchFigures f;
  if (steady_) {
    f = Average(window_first_, window_last_, window_beats_, window_p2p_sum_, window_exc_sum_);
    f.steady = true;
    f.wave_speed = WaveSpeed(f.frequency_hz);
  } else if (recent_count_ > 0) {
    double p2p = 0, exc = 0;
    for (int k = 0; k < recent_count_; ++k) {
      p2p += recent_[static_cast<size_t>(k)].peak_to_peak;
      exc += recent_[static_cast<size_t>(k)].excursion;
    }
    f = Average(recent_[0], recent_[static_cast<size_t>(recent_count_ - 1)], recent_count_, p2p,
                exc);
  }
  f.start_s = stretch_start_s_;
  f.end_s = stretch_last_s_;
  f.samples = stretch_samples_;
  return f;
}

void BeatMeter::EndStretch() {
  const StretchFigures f = CurrentFigures();
  if (!have_best_ || f.samples > best_.samples) best_ = f;
  have_best_ = true;
  in_stretch_ = false;
  in_beat_ = false;
}

StretchFigures BeatMeter::Longest() const {
  if (in_stretch_) {
    const StretchFigures f = CurrentFigures();
    if (!have_best_ || f.samples > best_.samples) return f;
  }
  return have_best_ ? best_ : StretchFigures{};
}

std::vector<double> BeatMeter::Pack() const {
  std::vector<double> v;
  Packer p(v);
  PackSample(p, prev_);
  p << in_stretch_ << stretch_start_s_ << stretch_last_s_ << stretch_samples_;
  points_.Pack(v);
  p << in_beat_;
  PackBeat(p, open_);
  p << open_min_ << open_max_ << open_emin_ << open_emax_ << open_nx_ << open_nz_ << open_period_
    << recent_count_;
  for (const Beat& b : recent_) PackBeat(p, b);
  p << steady_;
  PackBeat(p, window_first_);
  PackBeat(p, window_last_);
  p << window_beats_ << window_p2p_sum_ << window_exc_sum_;
  PackWave(p, window_wave_);
  PackFigures(p, best_);
  p << have_best_;
  return v;
}

bool BeatMeter::Unpack(const std::vector<double>& v, size_t& pos) {
  Unpacker u(v, pos);
  UnpackSample(u, prev_);
  u >> in_stretch_ >> stretch_start_s_ >> stretch_last_s_ >> stretch_samples_;
  if (!points_.Unpack(v, pos)) return false;
  u >> in_beat_;
  UnpackBeat(u, open_);
  u >> open_min_ >> open_max_ >> open_emin_ >> open_emax_ >> open_nx_ >> open_nz_ >> open_period_ >>
      recent_count_;
  for (Beat& b : recent_) UnpackBeat(u, b);
  u >> steady_;
  UnpackBeat(u, window_first_);
  UnpackBeat(u, window_last_);
  u >> window_beats_ >> window_p2p_sum_ >> window_exc_sum_;
  UnpackWave(u, window_wave_);
  UnpackFigures(u, best_);
  u >> have_best_;
  return u.ok() && recent_count_ >= 0 && recent_count_ <= kTransientBeats;
}

}  // namespace fish::world
