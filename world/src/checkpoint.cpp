#include "fish/world/checkpoint.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fnv.h"

namespace fish::world {
namespace {

using internal::Fnv;
using internal::Hex64;

// Writes "name v1 v2 ...\n" with doubles in exact hexadecimal form.
class Writer {
 public:
  Writer& Key(const char* name) {
    out_ += name;
    return *this;
  }
  Writer& D(double v) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::hex);
    out_ += ' ';
    out_.append(buf, r.ptr);
    return *this;
  }
  Writer& I(long long v) {
    out_ += ' ' + std::to_string(v);
    return *this;
  }
  void End() { out_ += '\n'; }
  std::string& text() { return out_; }

 private:
  std::string out_;
};

// Reads the fields back; any mismatch throws with the line number.
class Reader {
 public:
  explicit Reader(const std::string& text) : in_(text) {}
  void Line(const char* name) {
    std::string line;
    ++line_no_;
    if (!std::getline(in_, line))
      Fail(std::string("missing '") + name + "' (the file is truncated)");
    fields_.clear();
    std::istringstream ls(line);
    std::string f;
    ls >> f;
    if (f != name) Fail(std::string("expected '") + name + "', found '" + f + "'");
    while (ls >> f) fields_.push_back(f);
    pos_ = 0;
  }
  double D() {
    const std::string& f = Next();
    double v = 0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v, std::chars_format::hex);
    if (r.ec != std::errc() || r.ptr != f.data() + f.size()) Fail("bad number '" + f + "'");
    return v;
  }
  long long I() {
    const std::string& f = Next();
    long long v = 0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (r.ec != std::errc() || r.ptr != f.data() + f.size()) Fail("bad integer '" + f + "'");
    return v;
  }
  void Done() {
    if (pos_ != fields_.size()) Fail("unexpected extra values");
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error("line " + std::to_string(line_no_) + ": " + what);
  }

 private:
  const std::string& Next() {
    if (pos_ >= fields_.size()) Fail("too few values");
    return fields_[pos_++];
  }
  std::istringstream in_;
  std::vector<std::string> fields_;
  size_t pos_ = 0;
  int line_no_ = 0;
};

// One fish's fields.
void WriteFish(Writer& w, const Swimmer::Snapshot& f) {
  w.Key("nodes").I(f.state.positions.rows()).End();
  Writer& pos = w.Key("positions");
  for (Eigen::Index k = 0; k < f.state.positions.size(); ++k) pos.D(f.state.positions.data()[k]);
  w.End();
  Writer& vel = w.Key("velocities");
  for (Eigen::Index k = 0; k < f.state.velocities.size(); ++k) vel.D(f.state.velocities.data()[k]);
  w.End();
  Writer& act = w.Key("activation");
  for (double a : f.state.activation.values) act.D(a);
  w.End();
  const sim::ControllerState& s = f.controller;
  w.Key("controller")
      .I(static_cast<long long>(s.next))
      .I(static_cast<int>(s.action))
      .I(static_cast<int>(s.resume))
      .D(s.speed)
      .D(s.phase)
      .D(s.heading_ref)
      .D(s.turn_target)
      .D(s.turn_sign)
      .D(s.turn_start_yaw)
      .D(s.prev_yaw)
      .D(s.filtered_yaw)
      .I(s.started)
      .D(s.turn_phase)
      .D(s.cstart_start_s)
      .D(s.filtered_speed)
      .D(s.cycle_phase)
      .End();
  Writer& cur = w.Key("controller_output");
  for (double a : s.current.values) cur.D(a);
  w.End();
  w.Key("turns").I(static_cast<long long>(s.turns.size())).End();
  for (const sim::TurnRecord& t : s.turns)
    w.Key("turn")
        .D(t.start_s)
        .D(t.end_s)
        .I(t.ended)
        .D(t.commanded_deg)
        .D(t.achieved_deg)
        .I(t.timed_out)
        .I(t.interrupted)
        .D(t.settled_deg)
        .I(t.settling)
        .End();
  w.Key("heading").D(f.yaw_prev).D(f.yaw).I(static_cast<int>(f.last_action)).End();
  Writer& cmd = w.Key("command");
  for (double a : f.last_command.values) cmd.D(a);
  w.End();
  w.Key("fast_fibres")
      .I(f.state.activation.fast_fibres)
      .I(s.current.fast_fibres)
      .I(f.last_command.fast_fibres)
      .End();
  Writer& m = w.Key("meters").I(static_cast<long long>(f.meters.size()));
  for (double v : f.meters) m.D(v);
  w.End();
}

// Reads one fish's fields (of a fish with num_nodes nodes) at step and time.
Swimmer::Snapshot ReadFish(Reader& r, int num_nodes, std::int64_t step, double time) {
  Swimmer::Snapshot f;
  f.state.step = step;
  f.state.time = time;
  r.Line("nodes");
  if (r.I() != num_nodes) r.Fail("the checkpoint's fish has another number of nodes");
  r.Done();
  f.state.positions.resize(num_nodes, 3);
  f.state.velocities.resize(num_nodes, 3);
  r.Line("positions");
  for (Eigen::Index k = 0; k < f.state.positions.size(); ++k) f.state.positions.data()[k] = r.D();
  r.Done();
  r.Line("velocities");
  for (Eigen::Index k = 0; k < f.state.velocities.size(); ++k) f.state.velocities.data()[k] = r.D();
  r.Done();
  r.Line("activation");
  for (double& a : f.state.activation.values) a = r.D();
  r.Done();
  sim::ControllerState& s = f.controller;
  r.Line("controller");
  s.next = static_cast<std::uint64_t>(r.I());
  s.action = static_cast<sim::Action>(r.I());
  s.resume = static_cast<sim::Action>(r.I());
  s.speed = r.D();
  s.phase = r.D();
  s.heading_ref = r.D();
  s.turn_target = r.D();
  s.turn_sign = r.D();
  s.turn_start_yaw = r.D();
  s.prev_yaw = r.D();
  s.filtered_yaw = r.D();
  s.started = r.I() != 0;
  s.turn_phase = r.D();
  s.cstart_start_s = r.D();
  s.filtered_speed = r.D();
  s.cycle_phase = r.D();
  r.Done();
  r.Line("controller_output");
  for (double& a : s.current.values) a = r.D();
  r.Done();
  r.Line("turns");
  const long long turns = r.I();
  r.Done();
  if (turns < 0 || turns > 100000000) r.Fail("bad number of turns");
  for (long long k = 0; k < turns; ++k) {
    r.Line("turn");
    sim::TurnRecord t;
    t.start_s = r.D();
    t.end_s = r.D();
    t.ended = r.I() != 0;
    t.commanded_deg = r.D();
    t.achieved_deg = r.D();
    t.timed_out = r.I() != 0;
    t.interrupted = r.I() != 0;
    t.settled_deg = r.D();
    t.settling = r.I() != 0;
    r.Done();
    s.turns.push_back(t);
  }
  r.Line("heading");
  f.yaw_prev = r.D();
  f.yaw = r.D();
  f.last_action = static_cast<sim::Action>(r.I());
  r.Done();
  r.Line("command");
  for (double& a : f.last_command.values) a = r.D();
  r.Done();
  r.Line("fast_fibres");
  f.state.activation.fast_fibres = r.I() != 0;
  s.current.fast_fibres = r.I() != 0;
  f.last_command.fast_fibres = r.I() != 0;
  r.Done();
  r.Line("meters");
  const long long n = r.I();
  if (n < 0 || n > 1000000) r.Fail("bad number of meter values");
  f.meters.resize(static_cast<size_t>(n));
  for (double& v : f.meters) v = r.D();
  r.Done();
  return f;
}

}  // namespace

std::uint64_t ScenarioFingerprint(const config::ScenarioDef& scenario) {
  config::ScenarioDef s = scenario;
  s.simulation.duration_s = 0;
  s.output = {};
  s.fish_file.clear();
  // Every body inline, so a changed swimmer's fish file changes the fingerprint too.
  for (config::SwimmerDef& w : s.swimmers) w.fish_file.clear();
  return Fnv(config::ScenarioToYaml(s));
}

WorldCheckpoint TakeCheckpoint(const World& world, std::uint64_t fingerprint) {
  WorldCheckpoint c;
  c.fingerprint = fingerprint;
  c.fish.reserve(static_cast<size_t>(world.size()));
  for (int i = 0; i < world.size(); ++i) c.fish.push_back(world.fish(i).Save());
  return c;
}

bool RestoreCheckpoint(World& world, const WorldCheckpoint& c) {
  if (static_cast<int>(c.fish.size()) != world.size()) return false;
  // Every fish checked before any is changed.
  for (int i = 0; i < world.size(); ++i)
    if (!world.fish(i).Fits(c.fish[static_cast<size_t>(i)])) return false;
  for (int i = 0; i < world.size(); ++i) world.fish(i).Restore(c.fish[static_cast<size_t>(i)]);
  return true;
}

std::string SerializeCheckpoint(const WorldCheckpoint& c) {
  Writer w;
  w.Key("fishsim-checkpoint").I(kCheckpointVersion).End();
  w.text() += "fingerprint " + Hex64(c.fingerprint) + "\n";
  const sim::FishState& first = c.fish.front().state;
  w.Key("fish").I(static_cast<long long>(c.fish.size())).End();
  w.Key("step").I(first.step).End();
  w.Key("time").D(first.time).End();
  for (const Swimmer::Snapshot& f : c.fish) WriteFish(w, f);
  std::string text = w.text();
  text += "checksum " + Hex64(Fnv(text)) + "\n";
  return text;
}

sim::Result<WorldCheckpoint> LoadCheckpoint(const std::string& path, std::uint64_t fingerprint,
                                            const World& world) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return sim::Error{path + ": is a folder, not a checkpoint file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return sim::Error{path + ": cannot read the checkpoint"};
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  // Checksum first: a corrupted or truncated file is refused before anything is trusted.
  const size_t at = text.rfind("checksum ");
  if (at == std::string::npos || (at > 0 && text[at - 1] != '\n'))
    return sim::Error{path + ": not a complete fishsim checkpoint (no checksum line; truncated?)"};
  if (text.compare(at + 9, 16, Hex64(Fnv(text.substr(0, at)))) != 0)
    return sim::Error{path + ": checksum mismatch: the checkpoint is corrupted"};
  WorldCheckpoint c;
  try {
    Reader r(text.substr(0, at));
    r.Line("fishsim-checkpoint");
    const long long version = r.I();
    if (version != kCheckpointVersion)
      r.Fail("format version " + std::to_string(version) + ", this fishsim reads version " +
             std::to_string(kCheckpointVersion));
    r.Done();
    r.Line("fingerprint");  // (compared as text below)
    r.Line("fish");
    if (r.I() != world.size())
      r.Fail("the checkpoint holds another number of fish than the scenario's " +
             std::to_string(world.size()));
    r.Done();
    r.Line("step");
    const std::int64_t step = r.I();
    r.Done();
    r.Line("time");
    const double time = r.D();
    r.Done();
    for (int i = 0; i < world.size(); ++i)
      c.fish.push_back(ReadFish(r, world.fish(i).model().num_nodes(), step, time));
  } catch (const std::exception& e) {
    return sim::Error{path + ": " + e.what()};
  }
  // The fingerprint: the checkpoint must come from this model and scenario.
  const size_t f = text.find("\nfingerprint ");
  const std::string saved = f == std::string::npos ? "" : text.substr(f + 13, 16);
  if (saved != Hex64(fingerprint))
    return sim::Error{path +
                      ": the checkpoint was made for another model or scenario (fingerprint " +
                      saved + ", this scenario's is " + Hex64(fingerprint) + ")"};
  c.fingerprint = fingerprint;
  return c;
}

}  // namespace fish::world
