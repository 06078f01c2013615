#include "fish/world/trajectory_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "fish/sim/metrics.h"

namespace fish::world {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
const char* const kGroupNames[6] = {"front_left",   "front_right", "middle_left",
                                    "middle_right", "back_left",   "back_right"};

// Shortest round-trip text of a double: deterministic and exact.
void Put(std::string& line, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, r.ptr);
}

}  // namespace

TrajectoryWriter::TrajectoryWriter(std::ostream& out, const World& world, bool fish_column,
                                   bool nodes)
    : out_(out), fish_column_(fish_column), nodes_(nodes), num_nodes_(0) {
  for (int i = 0; i < world.size(); ++i)
    num_nodes_ = std::max(num_nodes_, world.fish(i).model().num_nodes());
}

void TrajectoryWriter::Header() {
  line_ = fish_column_ ? "fish," : "";
  line_ +=
      "t,com_x,com_y,com_z,yaw_deg,heading_deg,pitch_deg,roll_deg,speed_bl_per_s,tail_x,tail_y,"
      "tail_z,"
      "tail_offset_bl,action";
  for (const char* g : kGroupNames) line_ += std::string(",a_") + g;
  if (nodes_)
    for (int i = 0; i < num_nodes_; ++i)
      for (const char* q : {"x", "y", "z"}) line_ += ",n" + std::to_string(i) + "_" + q;
  out_ << line_ << "\n";
}

void TrajectoryWriter::Rows(const World& world) {
  for (int i = 0; i < world.size(); ++i) Row(world, i);
}

void TrajectoryWriter::Row(const World& world, int i) {
  const Swimmer& s = world.fish(i);
  const sim::FishModel& model = s.model();
  const sim::FishState& state = s.state();
  const sim::BodyFrame f = sim::ComputeBodyFrame(model, state);
  const sim::Attitude a = sim::ComputeAttitude(f);
  const sim::Vec3 c = sim::CenterOfMass(model, state);
  const sim::Vec3 v = sim::CenterOfMassVelocity(model, state);
  const sim::Vec3 tip = sim::TailTip(model, state);
  const double L = model.body_length;
  line_.clear();
  if (fish_column_) line_ += std::to_string(i) + ",";
  for (double x :
       {state.time, c.x(), c.y(), c.z(), s.yaw() * kRadToDeg, s.beat_heading() * kRadToDeg,
        a.pitch * kRadToDeg, a.roll * kRadToDeg, std::hypot(v.x(), v.z()) / L, tip.x(), tip.y(),
        tip.z(), (tip - f.origin).dot(f.right) / L}) {
    Put(line_, x);
    line_ += ',';
  }
  line_ += sim::ActionName(s.last_action());
  for (double g : s.last_command().values) {
    line_ += ',';
    Put(line_, g);
  }
  // Node columns for the largest body; a smaller body's missing nodes are empty cells.
  if (nodes_)
    for (int k = 0; k < num_nodes_; ++k)
      for (int q = 0; q < 3; ++q) {
        line_ += ',';
        if (k < model.num_nodes()) Put(line_, state.positions(k, q));
      }
  out_ << line_ << "\n";
}

}  // namespace fish::world
