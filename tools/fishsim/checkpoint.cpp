#include "fishsim/checkpoint.h"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fishsim {
namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

std::uint64_t Fnv(const std::string& text) {
  std::uint64_t h = kFnvOffset;
  for (unsigned char c : text) {
    h ^= c;
    h *= kFnvPrime;
  }
  return h;
}

std::string Hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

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

}  // namespace

std::uint64_t ScenarioFingerprint(const fish::config::ScenarioDef& scenario) {
  fish::config::ScenarioDef s = scenario;
  s.simulation.duration_s = 0;
  s.output = {};
  s.fish_file.clear();
  return Fnv(fish::config::ScenarioToYaml(s));
}

std::string SerializeCheckpoint(const RunCheckpoint& c) {
  Writer w;
  w.Key("fishsim-checkpoint").I(kCheckpointVersion).End();
  w.text() += "fingerprint " + Hex64(c.fingerprint) + "\n";
  w.Key("step").I(c.state.step).End();
  w.Key("time").D(c.state.time).End();
  w.Key("nodes").I(c.state.positions.rows()).End();
  Writer& pos = w.Key("positions");
  for (Eigen::Index k = 0; k < c.state.positions.size(); ++k) pos.D(c.state.positions.data()[k]);
  w.End();
  Writer& vel = w.Key("velocities");
  for (Eigen::Index k = 0; k < c.state.velocities.size(); ++k) vel.D(c.state.velocities.data()[k]);
  w.End();
  Writer& act = w.Key("activation");
  for (double a : c.state.activation.values) act.D(a);
  w.End();
  const fish::sim::ControllerState& s = c.controller;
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
      .End();
  Writer& cur = w.Key("controller_output");
  for (double a : s.current.values) cur.D(a);
  w.End();
  w.Key("turns").I(static_cast<long long>(s.turns.size())).End();
  for (const fish::sim::TurnRecord& t : s.turns)
    w.Key("turn")
        .D(t.start_s)
        .D(t.end_s)
        .I(t.ended)
        .D(t.commanded_deg)
        .D(t.achieved_deg)
        .I(t.timed_out)
        .End();
  w.Key("run").D(c.yaw_prev).D(c.yaw).D(c.yaw0).I(static_cast<int>(c.last_action)).End();
  std::string text = w.text();
  text += "checksum " + Hex64(Fnv(text)) + "\n";
  return text;
}

fish::sim::Result<RunCheckpoint> LoadCheckpoint(const std::string& path, std::uint64_t fingerprint,
                                                int num_nodes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fish::sim::Error{path + ": cannot read the checkpoint"};
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  // Checksum first: a corrupted or truncated file is refused before anything is trusted.
  const size_t at = text.rfind("checksum ");
  if (at == std::string::npos || (at > 0 && text[at - 1] != '\n'))
    return fish::sim::Error{path +
                            ": not a complete fishsim checkpoint (no checksum line; truncated?)"};
  if (text.compare(at + 9, 16, Hex64(Fnv(text.substr(0, at)))) != 0)
    return fish::sim::Error{path + ": checksum mismatch: the checkpoint is corrupted"};
  RunCheckpoint c;
  try {
    Reader r(text.substr(0, at));
    r.Line("fishsim-checkpoint");
    const long long version = r.I();
    if (version != kCheckpointVersion)
      r.Fail("format version " + std::to_string(version) + ", this fishsim reads version " +
             std::to_string(kCheckpointVersion));
    r.Done();
    r.Line("fingerprint");
    // (read as text below)
    r.Line("step");
    c.state.step = r.I();
    r.Done();
    r.Line("time");
    c.state.time = r.D();
    r.Done();
    r.Line("nodes");
    if (r.I() != num_nodes) r.Fail("the checkpoint's fish has another number of nodes");
    r.Done();
    c.state.positions.resize(num_nodes, 3);
    c.state.velocities.resize(num_nodes, 3);
    r.Line("positions");
    for (Eigen::Index k = 0; k < c.state.positions.size(); ++k) c.state.positions.data()[k] = r.D();
    r.Done();
    r.Line("velocities");
    for (Eigen::Index k = 0; k < c.state.velocities.size(); ++k)
      c.state.velocities.data()[k] = r.D();
    r.Done();
    r.Line("activation");
    for (double& a : c.state.activation.values) a = r.D();
    r.Done();
    fish::sim::ControllerState& s = c.controller;
    r.Line("controller");
    s.next = static_cast<std::uint64_t>(r.I());
    s.action = static_cast<fish::sim::Action>(r.I());
    s.resume = static_cast<fish::sim::Action>(r.I());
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
    r.Done();
    r.Line("controller_output");
    for (double& a : s.current.values) a = r.D();
    r.Done();
    r.Line("turns");
    const long long turns = r.I();
    r.Done();
    for (long long k = 0; k < turns; ++k) {
      r.Line("turn");
      fish::sim::TurnRecord t;
      t.start_s = r.D();
      t.end_s = r.D();
      t.ended = r.I() != 0;
      t.commanded_deg = r.D();
      t.achieved_deg = r.D();
      t.timed_out = r.I() != 0;
      r.Done();
      s.turns.push_back(t);
    }
    r.Line("run");
    c.yaw_prev = r.D();
    c.yaw = r.D();
    c.yaw0 = r.D();
    c.last_action = static_cast<fish::sim::Action>(r.I());
    r.Done();
  } catch (const std::exception& e) {
    return fish::sim::Error{path + ": " + e.what()};
  }
  // The fingerprint: the checkpoint must come from this model and scenario.
  const size_t f = text.find("\nfingerprint ");
  const std::string saved = f == std::string::npos ? "" : text.substr(f + 13, 16);
  if (saved != Hex64(fingerprint))
    return fish::sim::Error{
        path + ": the checkpoint was made for another model or scenario (fingerprint " + saved +
        ", this scenario's is " + Hex64(fingerprint) + ")"};
  c.fingerprint = fingerprint;
  return c;
}

}  // namespace fishsim
