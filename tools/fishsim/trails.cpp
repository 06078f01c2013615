#include "fishsim/trails.h"

#include <algorithm>

namespace fishsim {

Trails::Trails(int fish, double every_s, int capacity)
    : first_every_s_(every_s),
      every_s_(every_s),
      capacity_(std::max(2, capacity + capacity % 2)),
      points_(static_cast<size_t>(std::max(1, fish))),
      yaw_(points_.size()) {
  Clear();
}

void Trails::Clear() {
  every_s_ = first_every_s_;
  next_s_ = 0;
  time_.clear();
  for (auto& p : points_) p.clear();
  for (auto& y : yaw_) y.clear();
}

bool Trails::Due(double t) const { return time_.empty() || t >= next_s_; }

void Trails::Record(double t, const std::vector<fish::sim::Vec3>& com,
                    const std::vector<double>& yaw) {
  if (static_cast<int>(time_.size()) >= capacity_) Thin();
  time_.push_back(t);
  for (size_t i = 0; i < points_.size(); ++i) {
    points_[i].push_back(com[i]);
    yaw_[i].push_back(yaw[i]);
  }
  // The schedule, not the time of this sample: steps of dt do not land on it exactly.
  next_s_ = time_.size() == 1 ? t + every_s_ : next_s_ + every_s_;
}

void Trails::Thin() {
  // Keep samples 0, 2, 4, ...: the start stays, the spacing doubles. The next sample is then
  // due one (new, doubled) interval after the last kept one, which is the old schedule's next.
  auto keep_even = [](auto& v) {
    size_t k = 0;
    for (size_t i = 0; i < v.size(); i += 2) v[k++] = v[i];
    v.resize(k);
  };
  keep_even(time_);
  for (auto& p : points_) keep_even(p);
  for (auto& y : yaw_) keep_even(y);
  every_s_ *= 2;
}

int TrailCapacity(int n) { return n <= 512 ? 2048 : std::max(16, (1 << 20) / n); }

}  // namespace fishsim
