#include "fish_yaml.h"

#include <string>

#include "fish/config/scenario.h"
#include "fish/sim/model.h"

namespace fish::config::internal {
namespace {

const std::vector<std::string> kClassNames = {"cross", "muscle", "other"};
const std::vector<std::string> kSegmentNames = {"front", "middle", "back"};
const std::vector<std::string> kSideNames = {"left", "right"};

std::string Item(const std::string& list, size_t k) { return list + "[" + std::to_string(k) + "]"; }

}  // namespace

sim::FishDef ParseFish(const Doc& doc, const YAML::Node& node) {
  sim::FishDef fish;
  MapReader m(doc, node, "fish",
              {"name", "description", "time_scale", "body_length", "contracted_ratio",
               "fast_contracted_ratio", "classes", "nodes", "units", "muscles", "faces", "rings",
               "nose", "tail", "calibration"});
  if (auto v = m.Get("name"); v.IsDefined()) fish.name = ReadString(doc, v, "name");
  if (auto v = m.Get("description"); v.IsDefined()) ReadString(doc, v, "description");
  if (auto v = m.Get("time_scale"); v.IsDefined())
    fish.time_scale = ReadNumber(doc, v, "time_scale", 0, 1e6, true);
  if (auto v = m.Get("body_length"); v.IsDefined())
    fish.body_length = ReadNumber(doc, v, "body_length", 0, 1e12, true);
  if (auto v = m.Get("contracted_ratio"); v.IsDefined())
    fish.contracted_ratio = ReadNumber(doc, v, "contracted_ratio", 0, 1, true);
  if (auto v = m.Get("fast_contracted_ratio"); v.IsDefined())
    fish.fast_contracted_ratio =
        ReadNumber(doc, v, "fast_contracted_ratio", 0, fish.contracted_ratio, true);
  if (auto v = m.Get("calibration"); v.IsDefined()) {
    MapReader c(doc, v, "calibration", {"water_model", "dt", "midpoint_dt", "rosenbrock_w_dt"});
    sim::FishCalibration cal;
    cal.water_model = WaterModelNames()[ReadChoice(doc, c.Require("water_model"),
                                                   "calibration.water_model", WaterModelNames())];
    cal.dt_s = ReadNumber(doc, c.Require("dt"), "calibration.dt (s)", 0, 1e6, true);
    if (auto d = c.Get("midpoint_dt"); d.IsDefined())
      cal.midpoint_dt_s = ReadNumber(doc, d, "calibration.midpoint_dt (s)", 0, 1e6, true);
    if (auto d = c.Get("rosenbrock_w_dt"); d.IsDefined())
      cal.rosenbrock_w_dt_s = ReadNumber(doc, d, "calibration.rosenbrock_w_dt (s)", 0, 1e6, true);
    c.Done();
    fish.calibration = cal;
  }

  // classes: {cross: {stiffness, damping}, muscle: ..., other: ...}
  {
    MapReader classes(doc, m.Require("classes"), "classes", kClassNames);
    for (size_t c = 0; c < kClassNames.size(); ++c) {
      const std::string where = "classes." + kClassNames[c];
      MapReader k(doc, classes.Require(kClassNames[c]), where, {"stiffness", "damping"});
      fish.class_constants[c].stiffness =
          ReadNumber(doc, k.Require("stiffness"), where + ".stiffness", 0, 1e300);
      fish.class_constants[c].damping =
          ReadNumber(doc, k.Require("damping"), where + ".damping", 0, 1e300);
      k.Done();
    }
    classes.Done();
  }

  // nodes: [[x, y, z, mass], ...]
  const YAML::Node nodes = m.Require("nodes");
  RequireSequence(doc, nodes, "nodes");
  if (nodes.size() < 4) doc.Fail(nodes, "nodes: a fish needs at least 4 nodes");
  for (size_t k = 0; k < nodes.size(); ++k) {
    const YAML::Node n = nodes[k];
    RequireSequence(doc, n, Item("nodes", k) + " ([x, y, z, mass])", 4);
    sim::NodeDef nd;
    for (int q = 0; q < 3; ++q)
      nd.position[q] = ReadNumber(doc, n[q], Item("nodes", k) + " coordinate", -1e300, 1e300);
    nd.mass = ReadNumber(doc, n[3], Item("nodes", k) + " mass", 0, 1e300, true);
    fish.nodes.push_back(nd);
  }
  const int num_nodes = static_cast<int>(fish.nodes.size());
  auto node_index = [&](const YAML::Node& v, const std::string& what) {
    return ReadInt(doc, v, what, 0, num_nodes - 1);
  };

  // units: [[i, j, class], ...] or {i, j, class, stiffness, damping}
  const YAML::Node units = m.Require("units");
  RequireSequence(doc, units, "units");
  for (size_t k = 0; k < units.size(); ++k) {
    const YAML::Node u = units[k];
    sim::UnitDef ud;
    const std::string what = Item("units", k);
    if (u.IsSequence()) {
      RequireSequence(doc, u, what + " ([i, j, class])", 3);
      ud.i = node_index(u[0], what + " node i");
      ud.j = node_index(u[1], what + " node j");
      ud.unit_class =
          static_cast<sim::UnitClass>(ReadChoice(doc, u[2], what + " class", kClassNames));
    } else {
      MapReader um(doc, u, what, {"i", "j", "class", "stiffness", "damping"});
      ud.i = node_index(um.Require("i"), what + ".i");
      ud.j = node_index(um.Require("j"), what + ".j");
      ud.unit_class = static_cast<sim::UnitClass>(
          ReadChoice(doc, um.Require("class"), what + ".class", kClassNames));
      if (auto v = um.Get("stiffness"); v.IsDefined())
        ud.stiffness = ReadNumber(doc, v, what + ".stiffness", 0, 1e300);
      if (auto v = um.Get("damping"); v.IsDefined())
        ud.damping = ReadNumber(doc, v, what + ".damping", 0, 1e300);
      um.Done();
    }
    if (ud.i == ud.j) doc.Fail(u, what + ": both ends are node " + std::to_string(ud.i));
    fish.units.push_back(ud);
  }

  // muscles: [[unit, segment, side], ...]
  const YAML::Node muscles = m.Require("muscles");
  RequireSequence(doc, muscles, "muscles");
  for (size_t k = 0; k < muscles.size(); ++k) {
    const YAML::Node mu = muscles[k];
    const std::string what = Item("muscles", k);
    RequireSequence(doc, mu, what + " ([unit, segment, side])", 3);
    sim::MuscleDef md;
    md.unit = ReadInt(doc, mu[0], what + " unit", 0, static_cast<int>(fish.units.size()) - 1);
    md.segment = ReadChoice(doc, mu[1], what + " segment", kSegmentNames);
    md.side = static_cast<sim::Side>(ReadChoice(doc, mu[2], what + " side", kSideNames));
    fish.muscles.push_back(md);
  }

  // faces: [[a, b, c], [a, b, c, d], ...]
  const YAML::Node faces = m.Require("faces");
  RequireSequence(doc, faces, "faces");
  for (size_t k = 0; k < faces.size(); ++k) {
    const YAML::Node f = faces[k];
    const std::string what = Item("faces", k);
    RequireSequence(doc, f, what);
    if (f.size() != 3 && f.size() != 4) doc.Fail(f, what + " must list 3 or 4 corners");
    sim::FaceDef fd;
    for (size_t a = 0; a < f.size(); ++a) fd.corners.push_back(node_index(f[a], what + " corner"));
    fish.faces.push_back(fd);
  }

  // rings: [[top-right, top-left, bottom-left, bottom-right], ...]; nose; tail: [top, bottom]
  const YAML::Node rings = m.Require("rings");
  RequireSequence(doc, rings, "rings");
  for (size_t k = 0; k < rings.size(); ++k) {
    RequireSequence(doc, rings[k],
                    Item("rings", k) + " ([top-right, top-left, bottom-left, bottom-right])", 4);
    sim::RingDef r;
    for (int a = 0; a < 4; ++a) r[a] = node_index(rings[k][a], Item("rings", k) + " node");
    fish.rings.push_back(r);
  }
  fish.nose = node_index(m.Require("nose"), "nose");
  const YAML::Node tail = m.Require("tail");
  RequireSequence(doc, tail, "tail ([top, bottom])", 2);
  fish.tail = {node_index(tail[0], "tail top"), node_index(tail[1], "tail bottom")};
  m.Done();

  // The body as a whole (closed skin, muscles in every group, ...), reported at the fish.
  auto model = sim::BuildModel(fish);
  if (!model.ok()) doc.Fail(node, "fish: " + model.error().message);
  return fish;
}

const std::vector<std::string>& WaterModelNames() {
  static const std::vector<std::string> names = {sim::WaterModelName(sim::WaterModel::kTu),
                                                 sim::WaterModelName(sim::WaterModel::kLighthill),
                                                 sim::WaterModelName(sim::WaterModel::kTaylor)};
  return names;
}

void EmitFish(YAML::Emitter& out, const sim::FishDef& fish) {
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << fish.name;
  out << YAML::Key << "time_scale" << YAML::Value << Num(fish.time_scale);
  if (fish.body_length) out << YAML::Key << "body_length" << YAML::Value << Num(*fish.body_length);
  out << YAML::Key << "contracted_ratio" << YAML::Value << Num(fish.contracted_ratio);
  if (fish.fast_contracted_ratio)
    out << YAML::Key << "fast_contracted_ratio" << YAML::Value << Num(*fish.fast_contracted_ratio);
  if (fish.calibration)
    out << YAML::Key << "calibration" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
        << "water_model" << YAML::Value << fish.calibration->water_model << YAML::Key << "dt"
        << YAML::Value << Num(fish.calibration->dt_s);
  if (fish.calibration && fish.calibration->midpoint_dt_s > 0)
    out << YAML::Key << "midpoint_dt" << YAML::Value << Num(fish.calibration->midpoint_dt_s);
  if (fish.calibration && fish.calibration->rosenbrock_w_dt_s > 0)
    out << YAML::Key << "rosenbrock_w_dt" << YAML::Value
        << Num(fish.calibration->rosenbrock_w_dt_s);
  if (fish.calibration) out << YAML::EndMap;
  out << YAML::Key << "classes" << YAML::Value << YAML::BeginMap;
  for (size_t c = 0; c < kClassNames.size(); ++c)
    out << YAML::Key << kClassNames[c] << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
        << "stiffness" << YAML::Value << Num(fish.class_constants[c].stiffness) << YAML::Key
        << "damping" << YAML::Value << Num(fish.class_constants[c].damping) << YAML::EndMap;
  out << YAML::EndMap;
  out << YAML::Key << "nodes" << YAML::Value << YAML::BeginSeq;
  for (const sim::NodeDef& n : fish.nodes)
    out << YAML::Flow << YAML::BeginSeq << Num(n.position[0]) << Num(n.position[1])
        << Num(n.position[2]) << Num(n.mass) << YAML::EndSeq;
  out << YAML::EndSeq;
  out << YAML::Key << "units" << YAML::Value << YAML::BeginSeq;
  for (const sim::UnitDef& u : fish.units) {
    const std::string cls = kClassNames[static_cast<int>(u.unit_class)];
    if (u.stiffness || u.damping) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "i" << YAML::Value << u.i << YAML::Key
          << "j" << YAML::Value << u.j << YAML::Key << "class" << YAML::Value << cls;
      if (u.stiffness) out << YAML::Key << "stiffness" << YAML::Value << Num(*u.stiffness);
      if (u.damping) out << YAML::Key << "damping" << YAML::Value << Num(*u.damping);
      out << YAML::EndMap;
    } else {
      out << YAML::Flow << YAML::BeginSeq << u.i << u.j << cls << YAML::EndSeq;
    }
  }
  out << YAML::EndSeq;
  out << YAML::Key << "muscles" << YAML::Value << YAML::BeginSeq;
  for (const sim::MuscleDef& mu : fish.muscles)
    out << YAML::Flow << YAML::BeginSeq << mu.unit << kSegmentNames[mu.segment]
        << kSideNames[static_cast<int>(mu.side)] << YAML::EndSeq;
  out << YAML::EndSeq;
  out << YAML::Key << "faces" << YAML::Value << YAML::BeginSeq;
  for (const sim::FaceDef& f : fish.faces) out << YAML::Flow << f.corners;
  out << YAML::EndSeq;
  out << YAML::Key << "rings" << YAML::Value << YAML::BeginSeq;
  for (const sim::RingDef& r : fish.rings)
    out << YAML::Flow << YAML::BeginSeq << r[0] << r[1] << r[2] << r[3] << YAML::EndSeq;
  out << YAML::EndSeq;
  out << YAML::Key << "nose" << YAML::Value << fish.nose;
  out << YAML::Key << "tail" << YAML::Value << YAML::Flow << YAML::BeginSeq << fish.tail[0]
      << fish.tail[1] << YAML::EndSeq;
  out << YAML::EndMap;
}

}  // namespace fish::config::internal
