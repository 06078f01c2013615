#include "fish/world/path_meter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pack.h"

namespace fish::world {

TurnRadiusMeter::TurnRadiusMeter(double spacing, const sim::Vec3& start)
    : spacing_(spacing),
      last_x_(start.x()),
      last_z_(start.z()),
      best_(std::numeric_limits<double>::infinity()) {
  Resampled(start.x(), start.z());
}

void TurnRadiusMeter::Observe(const sim::Vec3& p) {
  // Resample at arc-length steps (linear interpolation between positions), as MinTurnRadius.
  double ax = last_x_, az = last_z_;
  const double bx = p.x(), bz = p.z();
  double seg = std::hypot(bx - ax, bz - az);
  while (carried_ + seg >= spacing_) {
    const double u = (spacing_ - carried_) / seg;
    ax += u * (bx - ax);
    az += u * (bz - az);
    Resampled(ax, az);
    seg = std::hypot(bx - ax, bz - az);
    carried_ = 0;
  }
  carried_ += seg;
  last_x_ = bx;
  last_z_ = bz;
}

void TurnRadiusMeter::Resampled(double cx, double cz) {
  // The circumradius of the last three resampled points.
  if (count_ >= 2) {
    const double ax = pts_[0], az = pts_[1], bx = pts_[2], bz = pts_[3];
    const double ab = std::hypot(bx - ax, bz - az);
    const double bc = std::hypot(cx - bx, cz - bz);
    const double ca = std::hypot(ax - cx, az - cz);
    const double cross2 = std::abs((bx - ax) * (cz - az) - (bz - az) * (cx - ax));
    if (cross2 > 1e-12 * ab * bc) best_ = std::min(best_, ab * bc * ca / (2.0 * cross2));
  }
  pts_ = {pts_[2], pts_[3], cx, cz};
  ++count_;
}

void TurnRadiusMeter::Pack(std::vector<double>& v) const {
  internal::Packer p(v);
  p << last_x_ << last_z_ << carried_ << pts_[0] << pts_[1] << pts_[2] << pts_[3] << count_
    << best_;
}

bool TurnRadiusMeter::Unpack(const std::vector<double>& v, size_t& pos) {
  internal::Unpacker u(v, pos);
  u >> last_x_ >> last_z_ >> carried_ >> pts_[0] >> pts_[1] >> pts_[2] >> pts_[3] >> count_ >>
      best_;
  return u.ok();
}

RecentPath::RecentPath(double dt, const GaitSample& start)
    // At least 10 ms a bin (rounded up to whole steps), so kBins bins hold at least 1.28 s.
    : steps_per_bin_(
          std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(0.01 / dt * (1 - 1e-9))))) {
  first_ = {start.t, start.com.x(), start.com.z(), start.yaw};
  yaw_now_ = start.yaw;
}

bool RecentPath::Observe(const GaitSample& s) {
  yaw_sum_ += s.yaw;
  yaw_now_ = s.yaw;
  if (++in_bin_ < steps_per_bin_) return false;
  bins_[static_cast<size_t>(closed_ % kBins)] = {s.t, s.com.x(), s.com.z(),
                                                 yaw_sum_ / static_cast<double>(in_bin_)};
  ++closed_;
  yaw_sum_ = 0.0;
  in_bin_ = 0;
  return true;
}

const RecentPath::Bin& RecentPath::Back(int k) const {
  return bins_[static_cast<size_t>((closed_ - 1 - k) % kBins)];
}

double RecentPath::MeanYaw(double window_s) const {
  if (closed_ == 0) return yaw_now_;
  // Whole bins back from the newest, then the fraction of the next that fills the window.
  const int kept = static_cast<int>(std::min<std::int64_t>(closed_, kBins));
  const double width = kept > 1 ? (Back(0).t - Back(kept - 1).t) / (kept - 1) : window_s;
  const double bins = std::min(window_s / width, static_cast<double>(kept));
  const int whole = static_cast<int>(std::floor(bins));
  double sum = 0;
  for (int k = 0; k < whole; ++k) sum += Back(k).yaw;
  const double frac = whole < kept ? bins - whole : 0.0;
  if (frac > 0) sum += frac * Back(whole).yaw;
  const double weight = whole + frac;
  return weight > 0 ? sum / weight : Back(0).yaw;
}

PathChord RecentPath::Chord(double window_s) const {
  if (closed_ == 0) return {};
  const int kept = static_cast<int>(std::min<std::int64_t>(closed_, kBins));
  const Bin& end = Back(0);
  // The start: the newest bin at least window_s before the end, else the oldest point kept.
  const Bin* start = closed_ <= kBins ? &first_ : &Back(kept - 1);
  for (int k = 1; k < kept; ++k)
    if (end.t - Back(k).t >= window_s - 1e-9) {
      start = &Back(k);
      break;
    }
  if (!(end.t > start->t)) return {end.t, end.t, 0.0};
  return {start->t, end.t, std::hypot(end.x - start->x, end.z - start->z) / (end.t - start->t)};
}

void RecentPath::Pack(std::vector<double>& v) const {
  internal::Packer p(v);
  for (const Bin& b : bins_) p << b.t << b.x << b.z << b.yaw;
  p << closed_ << first_.t << first_.x << first_.z << first_.yaw << yaw_sum_ << yaw_now_ << in_bin_;
}

bool RecentPath::Unpack(const std::vector<double>& v, size_t& pos) {
  internal::Unpacker u(v, pos);
  for (Bin& b : bins_) u >> b.t >> b.x >> b.z >> b.yaw;
  u >> closed_ >> first_.t >> first_.x >> first_.z >> first_.yaw >> yaw_sum_ >> yaw_now_ >> in_bin_;
  return u.ok() && closed_ >= 0;
}

TurnSpeedMeter::TurnSpeedMeter(const RecentPath& path, double start_s)
    : start_s_(start_s), before_(path.Speed(kBeforeS)) {}

void TurnSpeedMeter::Observe(const RecentPath& path) {
  // Only a whole window inside the turn (bins end on whole steps: a nanosecond of slack).
  const PathChord c = path.Chord(kWindowS);
  if (c.start_s < start_s_ - 1e-9 || c.end_s - c.start_s < kWindowS - 1e-9) return;
  max_ = windows_ > 0 ? std::max(max_, c.speed) : c.speed;
  min_ = windows_ > 0 ? std::min(min_, c.speed) : c.speed;
  ++windows_;
}

void TurnSpeedMeter::Pack(std::vector<double>& v) const {
  internal::Packer p(v);
  p << start_s_ << before_ << max_ << min_ << windows_;
}

bool TurnSpeedMeter::Unpack(const std::vector<double>& v, size_t& pos) {
  internal::Unpacker u(v, pos);
  u >> start_s_ >> before_ >> max_ >> min_ >> windows_;
  return u.ok() && windows_ >= 0;
}

}  // namespace fish::world
