#include "swimmers_yaml.h"

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "fish/config/search_path.h"
#include "fish_yaml.h"
#include "schedule_yaml.h"

namespace fish::config::internal {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kShapes = {"box", "sphere"};
/// Largest coordinate of a position, a centre or an extent, length units.
constexpr double kMaxCoordinate = 1e9;

// [x, y, z], each in [lo, hi] (open at lo when open_lo); what names the list.
sim::Vec3 ReadVec3(const Doc& doc, const YAML::Node& node, const std::string& what, double lo,
                   double hi, bool open_lo = false) {
  RequireSequence(doc, node, what + " ([x, y, z], length units)", 3);
  static const char* const kAxes[] = {"x", "y", "z"};
  sim::Vec3 v;
  for (int q = 0; q < 3; ++q)
    v[q] = ReadNumber(doc, node[q], what + " " + kAxes[q], lo, hi, open_lo);
  return v;
}

// The key that shares one FishDef among swimmers: the file with symbolic links and "..", "."
// resolved, so that two spellings of one file are one body.
std::string SharingKey(const fs::path& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path.lexically_normal().string() : canonical.string();
}

// A swimmer's fish: a file (shared through loaded, by SharingKey) or an inline mapping.
void ParseSwimmerFish(const Doc& doc, const YAML::Node& node, const std::string& what,
                      std::map<std::string, std::shared_ptr<const sim::FishDef>>& loaded,
                      SwimmerDef& swimmer) {
  if (node.IsMap()) {
    swimmer.fish = std::make_shared<const sim::FishDef>(ParseFish(doc, node));
    return;
  }
  const std::string written = ReadString(doc, node, what + " (a fish file path or a mapping)");
  swimmer.fish_file = FindFishFile(doc, node, written, what + ": ");
  const fs::path p(swimmer.fish_file);
  std::shared_ptr<const sim::FishDef>& fish = loaded[SharingKey(p)];
  if (!fish) {
    Doc fish_doc(swimmer.fish_file);
    fish = std::make_shared<const sim::FishDef>(ParseFish(fish_doc, LoadYamlFile(fish_doc)));
  }
  swimmer.fish = fish;
}

SwimmerDef ParseSwimmer(const Doc& doc, const YAML::Node& node, const std::string& what,
                        std::map<std::string, std::shared_ptr<const sim::FishDef>>& loaded,
                        bool cycle_defined) {
  SwimmerDef s;
  MapReader m(doc, node, what, {"fish", "position", "heading_deg", "schedule", "speed_delta"});
  if (auto v = m.Get("fish"); v.IsDefined()) ParseSwimmerFish(doc, v, what + ".fish", loaded, s);
  if (auto v = m.Get("position"); v.IsDefined())
    s.position = ReadVec3(doc, v, what + ".position", -kMaxCoordinate, kMaxCoordinate);
  if (auto v = m.Get("heading_deg"); v.IsDefined())
    s.heading_deg = ReadNumber(doc, v, what + ".heading_deg (degrees)", -360, 360);
  if (auto v = m.Get("schedule"); v.IsDefined())
    s.schedule = ParseSchedule(doc, v, what + ".schedule", cycle_defined);
  if (auto v = m.Get("speed_delta"); v.IsDefined())
    s.speed_delta = ReadNumber(doc, v, what + ".speed_delta", -1, 1);
  m.Done();
  return s;
}

// school.size for a box, school.radius for a sphere; the other is an error.
void ParseSchoolRegion(const Doc& doc, MapReader& m, SchoolDef& s) {
  const YAML::Node size = m.Get("size");
  const YAML::Node radius = m.Get("radius");
  if (s.shape == SchoolShape::kBox) {
    if (radius.IsDefined())
      doc.Fail(radius, "school.radius applies to a sphere; a box takes size [x, y, z]");
    if (!size.IsDefined())
      doc.Fail(m.node(), "school: a box needs size ([x, y, z], length units, each > 0)");
    s.size = ReadVec3(doc, size, "school.size", 0, kMaxCoordinate, true);
  } else {
    if (size.IsDefined()) doc.Fail(size, "school.size applies to a box; a sphere takes radius");
    if (!radius.IsDefined())
      doc.Fail(m.node(), "school: a sphere needs radius (length units, > 0)");
    s.radius = ReadNumber(doc, radius, "school.radius (length units)", 0, kMaxCoordinate, true);
  }
}

}  // namespace

std::string FindFishFile(const Doc& doc, const YAML::Node& node, const std::string& written,
                         const std::string& prefix) {
  const std::string folder = doc.FolderOf(node);
  const std::optional<std::string> found = FindDataFile(written, folder);
  const std::string looked = (fs::path(folder) / written).lexically_normal().string();
  std::error_code ec;
  if (!found && fs::is_directory(looked, ec))
    doc.Fail(node, prefix + "fish file '" + written + "' is a folder, not a file (" + looked + ")");
  if (!found || !fs::is_regular_file(*found, ec))
    doc.Fail(node, prefix + "fish file '" + written + "' not found (looked for " + looked +
                       " and in the search path)");
  return *found;
}

std::vector<SwimmerDef> ParseSwimmers(const Doc& doc, const YAML::Node& node, bool cycle_defined) {
  RequireSequence(doc, node, "swimmers");
  if (node.size() > static_cast<size_t>(kMaxFish))
    doc.Fail(node, "swimmers: " + std::to_string(node.size()) + " swimmers, more than the " +
                       std::to_string(kMaxFish) + " fish a scenario may hold");
  std::map<std::string, std::shared_ptr<const sim::FishDef>> loaded;
  std::vector<SwimmerDef> out;
  out.reserve(node.size());
  for (size_t k = 0; k < node.size(); ++k)
    out.push_back(
        ParseSwimmer(doc, node[k], "swimmers[" + std::to_string(k) + "]", loaded, cycle_defined));
  return out;
}

SchoolDef ParseSchool(const Doc& doc, const YAML::Node& node, int num_swimmers) {
  SchoolDef s;
  MapReader m(doc, node, "school",
              {"count", "shape", "center", "size", "radius", "heading_deg", "heading_spread_deg",
               "speed_spread", "clearance", "seed"});
  const YAML::Node count = m.Require("count");
  s.count = static_cast<int>(ReadWholeNumber(doc, count, "school.count", 1, kMaxFish));
  if (num_swimmers + s.count > kMaxFish)
    doc.Fail(count, "school.count: with the " + std::to_string(num_swimmers) +
                        " swimmers the scenario would hold " +
                        std::to_string(num_swimmers + s.count) + " fish, more than " +
                        std::to_string(kMaxFish));
  if (auto v = m.Get("shape"); v.IsDefined())
    s.shape =
        ReadChoice(doc, v, "school.shape", kShapes) == 0 ? SchoolShape::kBox : SchoolShape::kSphere;
  if (auto v = m.Get("center"); v.IsDefined())
    s.center = ReadVec3(doc, v, "school.center", -kMaxCoordinate, kMaxCoordinate);
  ParseSchoolRegion(doc, m, s);
  auto number = [&](const char* key, const std::string& what, double& out, double lo, double hi) {
    if (auto v = m.Get(key); v.IsDefined()) out = ReadNumber(doc, v, what, lo, hi);
  };
  number("heading_deg", "school.heading_deg (degrees)", s.heading_deg, -360, 360);
  number("heading_spread_deg", "school.heading_spread_deg (degrees)", s.heading_spread_deg, 0, 180);
  number("speed_spread", "school.speed_spread", s.speed_spread, 0, 1);
  number("clearance", "school.clearance (length units)", s.clearance, 0, kMaxCoordinate);
  if (auto v = m.Get("seed"); v.IsDefined())
    s.seed = static_cast<std::uint64_t>(
        ReadWholeNumber(doc, v, "school.seed", 0, std::int64_t{1} << 53));
  m.Done();
  return s;
}

void EmitSwimmers(YAML::Emitter& out, const std::vector<SwimmerDef>& swimmers) {
  out << YAML::BeginSeq;
  for (const SwimmerDef& s : swimmers) {
    out << YAML::BeginMap;
    if (!s.fish_file.empty()) {
      std::error_code ec;
      const fs::path abs = fs::absolute(s.fish_file, ec);
      out << YAML::Key << "fish" << YAML::Value
          << (ec ? s.fish_file : abs.lexically_normal().string());
    } else if (s.fish) {
      out << YAML::Key << "fish" << YAML::Value;
      EmitFish(out, *s.fish);
    }
    if (s.position)
      out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq
          << Num(s.position->x()) << Num(s.position->y()) << Num(s.position->z()) << YAML::EndSeq;
    out << YAML::Key << "heading_deg" << YAML::Value << Num(s.heading_deg);
    out << YAML::Key << "speed_delta" << YAML::Value << Num(s.speed_delta);
    if (!s.schedule.empty()) {
      out << YAML::Key << "schedule" << YAML::Value;
      EmitSchedule(out, s.schedule);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void EmitSchool(YAML::Emitter& out, const SchoolDef& s) {
  auto vec = [&](const sim::Vec3& v) {
    out << YAML::Flow << YAML::BeginSeq << Num(v.x()) << Num(v.y()) << Num(v.z()) << YAML::EndSeq;
  };
  out << YAML::BeginMap;
  out << YAML::Key << "count" << YAML::Value << s.count;
  out << YAML::Key << "shape" << YAML::Value << kShapes[s.shape == SchoolShape::kBox ? 0 : 1];
  out << YAML::Key << "center" << YAML::Value;
  vec(s.center);
  if (s.shape == SchoolShape::kBox) {
    out << YAML::Key << "size" << YAML::Value;
    vec(s.size);
  } else {
    out << YAML::Key << "radius" << YAML::Value << Num(s.radius);
  }
  out << YAML::Key << "heading_deg" << YAML::Value << Num(s.heading_deg);
  out << YAML::Key << "heading_spread_deg" << YAML::Value << Num(s.heading_spread_deg);
  out << YAML::Key << "speed_spread" << YAML::Value << Num(s.speed_spread);
  out << YAML::Key << "clearance" << YAML::Value << Num(s.clearance);
  out << YAML::Key << "seed" << YAML::Value << std::to_string(s.seed);
  out << YAML::EndMap;
}

}  // namespace fish::config::internal
