// LayOutSwimmers: every fish of a scenario placed, the school's by seeded rejection sampling in
// a uniform grid so that no two bounding capsules come closer than the clearance.

#include "layout.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "fish/sim/model.h"

namespace fish::config {
namespace internal {
namespace {

using sim::Vec3;

/// Candidates drawn for one school fish before the layout gives up.
constexpr int kMaxTries = 1000;
/// Draws of a point in the unit cube before a sphere's candidate falls back to the centre (the
/// chance of needing more is 0.48^64, about 1e-20).
constexpr int kMaxBallDraws = 64;

// A body's bounding capsule at rest, relative to its rest centre of mass.
struct Body {
  Vec3 com = Vec3::Zero();   // rest centre of mass (mass-weighted mean of the nodes)
  Vec3 nose = Vec3::Zero();  // nose node - com
  Vec3 tail = Vec3::Zero();  // tail tip (midpoint of the two tail nodes) - com
  double radius = 0;         // farthest node from the nose-tail segment
  double reach = 0;          // farthest capsule point from com
};

// A capsule placed in the world: the segment a-b with a radius, and the fish's centre of mass.
struct Capsule {
  Vec3 a, b;
  double radius = 0;
  Vec3 center;
};

std::string Fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

double Clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

// Distance from point p to the segment a-b.
double PointSegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? Clamp01((p - a).dot(d) / len2) : 0.0;
  return (p - (a + t * d)).norm();
}

// Distance between the segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection, 5.1.9).
double SegmentDistance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (a == 0 && e == 0) return r.norm();
  if (a == 0) return PointSegmentDistance(p1, p2, q2);
  if (e == 0) return PointSegmentDistance(p2, p1, q1);
  const double b = d1.dot(d2), c = d1.dot(r);
  const double denom = a * e - b * b;  // >= 0; 0 for parallel segments
  // The closest point of line 1 to line 2, clamped; then segment 2's, then segment 1's again.
  double s = denom > 1e-12 * a * e ? Clamp01((b * f - c * e) / denom) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = Clamp01(-c / a);
  } else if (t > 1) {
    t = 1;
    s = Clamp01((b - c) / a);
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

// The gap between two capsules' surfaces (negative when they overlap), length units.
double Gap(const Capsule& x, const Capsule& y) {
  return SegmentDistance(x.a, x.b, y.a, y.b) - x.radius - y.radius;
}

// The bounding capsule of a body's rest pose (the model's rest positions, body_length applied).
sim::Result<Body> BodyOf(const sim::FishDef& def) {
  auto built = sim::BuildModel(def);
  if (!built.ok()) return sim::Error{"fish: " + built.error().message};
  const sim::FishModel& m = built.value();
  Body body;
  for (int i = 0; i < m.num_nodes(); ++i) body.com += m.masses[i] * m.rest_positions[i];
  body.com /= m.total_mass;
  const Vec3 nose = m.rest_positions[m.nose];
  const Vec3 tail = 0.5 * (m.rest_positions[m.tail[0]] + m.rest_positions[m.tail[1]]);
  for (const Vec3& p : m.rest_positions)
    body.radius = std::max(body.radius, PointSegmentDistance(p, nose, tail));
  body.nose = nose - body.com;
  body.tail = tail - body.com;
  body.reach = std::max(body.nose.norm(), body.tail.norm()) + body.radius;
  return body;
}

// v turned about +y by heading a (radians): yaw positive = to the left, +x toward -z.
Vec3 Yaw(const Vec3& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {v.x() * c + v.z() * s, v.y(), -v.x() * s + v.z() * c};
}

// The body's capsule turned by heading_deg about its centre of mass, which is put at center.
Capsule Place(const Body& body, const Vec3& center, double heading_deg) {
  const double a = heading_deg * std::numbers::pi / 180.0;
  return {center + Yaw(body.nose, a), center + Yaw(body.tail, a), body.radius, center};
}

// Placed fish by cell of a uniform grid over their centres of mass. With the cell no smaller
// than the largest reach of two fish plus the clearance, a fish can only come within the
// clearance of fish in its own cell and the 26 around it.
class Grid {
 public:
  explicit Grid(double cell) : inv_cell_(1.0 / cell) {}

  void Insert(int fish, const Vec3& center) { cells_[CellOf(center)].push_back(fish); }

  // Calls visit(j) for every fish j in the 27 cells around center until it returns true;
  // returns whether one did.
  template <typename Visit>
  bool AnyNear(const Vec3& center, Visit&& visit) const {
    const Key c = CellOf(center);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find({c.x + dx, c.y + dy, c.z + dz});
          if (it == cells_.end()) continue;
          for (int j : it->second)
            if (visit(j)) return true;
        }
    return false;
  }

 private:
  struct Key {
    std::int64_t x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v); };
      return static_cast<size_t>(u(k.x) * 73856093u ^ u(k.y) * 19349663u ^ u(k.z) * 83492791u);
    }
  };
  // Cell indices are clamped (monotonically, so neighbours stay neighbours) far beyond any
  // coordinate a scenario allows, keeping them clear of integer overflow.
  Key CellOf(const Vec3& p) const {
    const auto index = [&](double v) {
      return static_cast<std::int64_t>(std::clamp(std::floor(v * inv_cell_), -1e15, 1e15));
    };
    return {index(p.x()), index(p.y()), index(p.z())};
  }

  double inv_cell_;
  std::unordered_map<Key, std::vector<int>, KeyHash> cells_;
};

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15u;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9u;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebu;
  return x ^ (x >> 31);
}

// School fish `index`'s own generator: mt19937_64's output is fixed by the standard, and so are
// the doubles made from it here (std::uniform_real_distribution's are not).
std::mt19937_64 FishGenerator(std::uint64_t seed, int index) {
  return std::mt19937_64(SplitMix64(SplitMix64(seed) ^ static_cast<std::uint64_t>(index)));
}

// U[0, 1) from the top 53 bits.
double Uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
// U[-1, 1).
double UniformSigned(std::mt19937_64& g) { return 2.0 * Uniform(g) - 1.0; }

// A centre of mass uniform in the school's region (x, y, z drawn in that order).
Vec3 DrawCenter(const SchoolDef& s, std::mt19937_64& g) {
  if (s.shape == SchoolShape::kBox) {
    const double x = Uniform(g) - 0.5;
    const double y = Uniform(g) - 0.5;
    const double z = Uniform(g) - 0.5;
    return s.center + Vec3(x, y, z).cwiseProduct(s.size);
  }
  // Sphere: a point of the cube [-1, 1)^3 kept when it lies in the unit ball.
  for (int k = 0; k < kMaxBallDraws; ++k) {
    const double x = UniformSigned(g);
    const double y = UniformSigned(g);
    const double z = UniformSigned(g);
    if (x * x + y * y + z * z <= 1.0) return s.center + s.radius * Vec3(x, y, z);
  }
  return s.center;
}

// Values a hand-made SchoolDef may hold that the loader would have refused.
std::optional<std::string> CheckSchool(const SchoolDef& s, size_t num_swimmers) {
  if (s.count < 1 || s.count > kMaxFish)
    return "school: count must be in [1, " + std::to_string(kMaxFish) + "] (got " +
           std::to_string(s.count) + ")";
  if (num_swimmers + static_cast<size_t>(s.count) > static_cast<size_t>(kMaxFish))
    return "school: " + std::to_string(num_swimmers) + " swimmers and " + std::to_string(s.count) +
           " school fish exceed " + std::to_string(kMaxFish) + " fish";
  const bool box = s.shape == SchoolShape::kBox;
  if (box && !(s.size.allFinite() && s.size.minCoeff() > 0))
    return std::string("school: a box's size must be finite and > 0 along x, y and z");
  if (!box && !(std::isfinite(s.radius) && s.radius > 0))
    return "school: a sphere's radius must be finite and > 0 (got " + Fmt(s.radius) + ")";
  if (!(s.center.allFinite() && std::isfinite(s.heading_deg) && s.heading_spread_deg >= 0 &&
        std::isfinite(s.heading_spread_deg) && s.speed_spread >= 0 &&
        std::isfinite(s.speed_spread) && s.clearance >= 0 && std::isfinite(s.clearance)))
    return std::string(
        "school: center, heading_deg, the spreads and the clearance must be finite, the spreads "
        "and the clearance >= 0");
  return std::nullopt;
}

std::string CannotPlace(const SchoolDef& s, int fish) {
  const std::string region = s.shape == SchoolShape::kBox
                                 ? "a box of " + Fmt(s.size.x()) + " x " + Fmt(s.size.y()) + " x " +
                                       Fmt(s.size.z()) + " length units"
                                 : "a sphere of radius " + Fmt(s.radius) + " length units";
  const std::string clearance =
      s.clearance > 0 ? " with clearance " + Fmt(s.clearance) + " length units" : "";
  const std::string what = s.shape == SchoolShape::kBox ? "box" : "sphere";
  return "school: cannot place fish " + std::to_string(fish + 1) + " of " +
         std::to_string(s.count) + " without overlap" + clearance + " in " + region + " after " +
         std::to_string(kMaxTries) + " tries; make the " + what + " larger or count smaller" +
         (s.clearance > 0 ? " (or clearance smaller)" : "");
}

std::string Overlaps(int k, int j, const Capsule& x, const Capsule& y) {
  return "swimmers[" + std::to_string(k) + "] overlaps swimmers[" + std::to_string(j) +
         "]: the axes of their bounding capsules (nose to tail tip) are " +
         Fmt(SegmentDistance(x.a, x.b, y.a, y.b)) + " length units apart, less than their radii " +
         Fmt(x.radius) + " + " + Fmt(y.radius) +
         "; move them apart (position) or turn them (heading_deg)";
}

// Every fish placed so far, and the grid that finds their neighbours.
struct Placement {
  explicit Placement(double cell) : grid(cell) {}
  void Add(const Capsule& c) {
    grid.Insert(static_cast<int>(placed.size()), c.center);
    placed.push_back(c);
  }
  // A placed fish whose capsule comes closer than clearance to c (the lowest-numbered one when
  // lowest, else the first found), or -1.
  int FirstCloser(const Capsule& c, double clearance, bool lowest) const {
    int found = -1;
    grid.AnyNear(c.center, [&](int j) {
      if ((found >= 0 && j > found) || Gap(c, placed[j]) >= clearance) return false;
      found = j;
      return !lowest;
    });
    return found;
  }
  Grid grid;
  std::vector<Capsule> placed;
};

// Each body once (fish shared by pointer), and the largest reach among them.
struct Bodies {
  std::map<const sim::FishDef*, Body> by_fish;
  double max_reach = 0;
};

std::optional<LayoutFailure> CollectBodies(const ScenarioDef& sc, Bodies& bodies) {
  auto add = [&](const sim::FishDef* def, int swimmer) -> std::optional<LayoutFailure> {
    if (bodies.by_fish.count(def)) return std::nullopt;
    auto body = BodyOf(*def);
    if (!body.ok()) return LayoutFailure{body.error().message, swimmer};
    bodies.max_reach = std::max(bodies.max_reach, body.value().reach);
    bodies.by_fish.emplace(def, body.value());
    return std::nullopt;
  };
  for (size_t k = 0; k < sc.swimmers.size(); ++k) {
    const sim::FishDef* def = sc.swimmers[k].fish ? sc.swimmers[k].fish.get() : &sc.fish;
    if (auto f = add(def, sc.swimmers[k].fish ? static_cast<int>(k) : kLayoutSchool)) return f;
  }
  if (sc.school)
    if (auto f = add(&sc.fish, kLayoutSchool)) return f;
  return std::nullopt;
}

// The swimmers as listed, each checked against those before it.
std::optional<LayoutFailure> PlaceSwimmers(const ScenarioDef& sc, const Bodies& bodies,
                                           Placement& placement) {
  for (size_t k = 0; k < sc.swimmers.size(); ++k) {
    const SwimmerDef& s = sc.swimmers[k];
    const Body& body = bodies.by_fish.at(s.fish ? s.fish.get() : &sc.fish);
    const Capsule c = Place(body, s.position.value_or(body.com), s.heading_deg);
    const int j = placement.FirstCloser(c, 0.0, true);
    if (j >= 0)
      return LayoutFailure{Overlaps(static_cast<int>(k), j, c, placement.placed[j]),
                           static_cast<int>(k)};
    placement.Add(c);
  }
  return std::nullopt;
}

// The school's fish, each by rejection sampling from its own generator; appended to out.
std::optional<LayoutFailure> PlaceSchool(const ScenarioDef& sc, const Body& body,
                                         Placement& placement, std::vector<SwimmerDef>& out) {
  const SchoolDef& s = *sc.school;
  for (int i = 0; i < s.count; ++i) {
    std::mt19937_64 g = FishGenerator(s.seed, i);
    bool placed = false;
    for (int attempt = 0; attempt < kMaxTries && !placed; ++attempt) {
      const Vec3 center = DrawCenter(s, g);
      const double heading = s.heading_deg + s.heading_spread_deg * UniformSigned(g);
      const Capsule c = Place(body, center, heading);
      if (placement.FirstCloser(c, s.clearance, false) >= 0) continue;
      placement.Add(c);
      SwimmerDef fish;
      fish.position = center;
      fish.heading_deg = heading;
      fish.speed_delta = s.speed_spread * UniformSigned(g);
      out.push_back(std::move(fish));
      placed = true;
    }
    if (!placed) return LayoutFailure{CannotPlace(s, i), kLayoutSchool};
  }
  return std::nullopt;
}

}  // namespace

Layout LayOut(const ScenarioDef& sc) {
  Layout result;
  if (sc.swimmers.empty() && !sc.school) {
    result.fish.emplace_back();
    return result;
  }
  if (sc.school)
    if (auto msg = CheckSchool(*sc.school, sc.swimmers.size())) {
      result.failure = LayoutFailure{*msg, kLayoutSchool};
      return result;
    }
  Bodies bodies;
  result.failure = CollectBodies(sc, bodies);
  if (result.failure) return result;
  const double clearance = sc.school ? sc.school->clearance : 0.0;
  Placement placement(2.0 * bodies.max_reach + clearance);
  const size_t total = sc.swimmers.size() + (sc.school ? sc.school->count : 0);
  placement.placed.reserve(total);
  result.failure = PlaceSwimmers(sc, bodies, placement);
  if (!result.failure) {
    result.fish.reserve(total);
    result.fish.insert(result.fish.end(), sc.swimmers.begin(), sc.swimmers.end());
    if (sc.school)
      result.failure = PlaceSchool(sc, bodies.by_fish.at(&sc.fish), placement, result.fish);
  }
  if (result.failure) result.fish.clear();
  return result;
}

}  // namespace internal

sim::Result<std::vector<SwimmerDef>> LayOutSwimmers(const ScenarioDef& scenario) {
  try {
    internal::Layout layout = internal::LayOut(scenario);
    if (layout.failure) return sim::Error{layout.failure->message};
    return std::move(layout.fish);
  } catch (const std::exception& e) {  // std::bad_alloc: nothing leaves fish::config
    return sim::Error{std::string("laying out the fish: ") + e.what()};
  }
}

}  // namespace fish::config
