#include "effort_meter.h"

namespace fish::tune {

void EffortMeter::Add(const world::World& w) {
  for (int i = 0; i < w.size(); ++i) {
    const auto& a = w.fish(i).state().activation.values;
    static_assert(std::tuple_size_v<std::decay_t<decltype(a)>> == 6, "six muscle groups");
    Groups& p = prev_[static_cast<size_t>(i)];
    Groups& p2 = prev2_[static_cast<size_t>(i)];
    for (size_t g = 0; g < a.size(); ++g) {
      sum_a2_ += a[g] * a[g];
      ++n_a_;
      if (steps_ >= 1) {
        const double rate = (a[g] - p[g]) / dt_;
        sum_rate2_ += rate * rate;
        ++n_rate_;
      }
      if (steps_ >= 2) {
        const double accel = (a[g] - 2.0 * p[g] + p2[g]) / (dt_ * dt_);
        sum_accel2_ += accel * accel;
        ++n_accel_;
      }
      p2[g] = p[g];
      p[g] = a[g];
    }
  }
  ++steps_;
}

void EffortMeter::AddTo(nlohmann::ordered_json& s) const {
  auto mean = [](double sum, long long n) {
    return n > 0 ? nlohmann::ordered_json(sum / static_cast<double>(n))
                 : nlohmann::ordered_json(nullptr);
  };
  s["effort"] = mean(sum_a2_, n_a_);
  s["activation_rate"] = mean(sum_rate2_, n_rate_);
  s["activation_accel"] = mean(sum_accel2_, n_accel_);
}

}  // namespace fish::tune
