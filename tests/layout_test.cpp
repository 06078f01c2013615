// LayOutSwimmers (config/src/layout.cpp): the fish of a scenario, the school's placed at random
// without overlap. Every check here recomputes the fish's poses and capsules on its own, from the
// documented meaning of position and heading_deg, and compares pairs by brute force.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/sim/default_fish.h"
#include "fish/sim/metrics.h"
#include "fish/sim/model.h"
#include "fish/sim/state.h"

namespace fish::config {
namespace {

using sim::Vec3;

constexpr double kPi = std::numbers::pi;

sim::FishModel ModelOf(const sim::FishDef& def) {
  auto m = sim::BuildModel(def);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.value();
}

// The rest state turned by heading_deg about the vertical through its centre of mass (left
// positive: +x toward -z), then moved so that the centre of mass is at position (absent = where
// the fish file puts it): SwimmerDef's documented meaning.
sim::FishState Pose(const sim::FishModel& model, const SwimmerDef& s) {
  sim::FishState state = sim::RestState(model);
  const Vec3 com = sim::CenterOfMass(model, state);
  const Vec3 target = s.position.value_or(com);
  const double a = s.heading_deg * kPi / 180.0;
  for (int i = 0; i < model.num_nodes(); ++i) {
    const Vec3 r = state.positions.row(i).transpose() - com;
    const Vec3 turned(r.x() * std::cos(a) + r.z() * std::sin(a), r.y(),
                      -r.x() * std::sin(a) + r.z() * std::cos(a));
    state.positions.row(i) = (target + turned).transpose();
  }
  return state;
}

// A bounding capsule, from a posed state.
struct Capsule {
  Vec3 a, b;
  double radius;
};

double PointSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - a - t * d).norm();
}

// Nose to tail tip; radius the farthest node from that segment (the same in every pose).
Capsule CapsuleOf(const sim::FishModel& model, const sim::FishState& state) {
  Capsule c{state.positions.row(model.nose).transpose(), sim::TailTip(model, state), 0.0};
  for (int i = 0; i < model.num_nodes(); ++i)
    c.radius = std::max(c.radius, PointSegment(state.positions.row(i).transpose(), c.a, c.b));
  return c;
}

// Segment-segment distance by a different route from the library's: golden-section search over
// s of the exact point-segment distance (a convex function of s).
double SegmentSegment(const Capsule& x, const Capsule& y) {
  auto f = [&](double s) { return PointSegment(x.a + s * (x.b - x.a), y.a, y.b); };
  double lo = 0, hi = 1;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 80; ++k) {
    const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
    if (f(m1) < f(m2))
      hi = m2;
    else
      lo = m1;
  }
  return std::min({f(lo), f(0.0), f(1.0)});
}

double Gap(const Capsule& x, const Capsule& y) {
  return SegmentSegment(x, y) - x.radius - y.radius;
}

// A lower bound of Gap: from the segments' midpoints, each segment within half its length.
double GapBound(const Capsule& x, const Capsule& y) {
  return (0.5 * (x.a + x.b - y.a - y.b)).norm() - 0.5 * ((x.b - x.a).norm() + (y.b - y.a).norm()) -
         x.radius - y.radius;
}

ScenarioDef DefaultScenario() {
  ScenarioDef sc;
  sc.fish = sim::DefaultFishDef();
  return sc;
}

SchoolDef Box(int count, Vec3 size) {
  SchoolDef s;
  s.count = count;
  s.size = size;
  return s;
}

std::vector<SwimmerDef> LayOutOrFail(const ScenarioDef& sc) {
  auto r = LayOutSwimmers(sc);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : std::vector<SwimmerDef>{};
}

// Every pair of the laid-out fish at least clearance apart, brute force over their poses.
void ExpectNoOverlap(const ScenarioDef& sc, const std::vector<SwimmerDef>& fish, double clearance) {
  const sim::FishModel model = ModelOf(sc.fish);
  std::vector<Capsule> caps;
  for (const SwimmerDef& s : fish)
    caps.push_back(
        CapsuleOf(s.fish ? ModelOf(*s.fish) : model, Pose(s.fish ? ModelOf(*s.fish) : model, s)));
  double worst = 1e300;
  for (size_t i = 0; i < caps.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (GapBound(caps[i], caps[j]) < clearance + 1)  // else the pair is surely clear
        worst = std::min(worst, Gap(caps[i], caps[j]));
  EXPECT_GE(worst, clearance - 1e-9);
}

TEST(LayOut, NeitherSwimmersNorSchoolGivesOneFishAsInItsFile) {
  const auto fish = LayOutOrFail(DefaultScenario());
  ASSERT_EQ(fish.size(), 1u);
  EXPECT_EQ(fish[0].fish, nullptr);
  EXPECT_EQ(fish[0].fish_file, "");
  EXPECT_FALSE(fish[0].position.has_value());
  EXPECT_EQ(fish[0].heading_deg, 0.0);
  EXPECT_EQ(fish[0].speed_delta, 0.0);
  EXPECT_TRUE(fish[0].schedule.empty());
}

TEST(LayOut, SwimmersComeFirstAsListedThenTheSchool) {
  ScenarioDef sc = DefaultScenario();
  SwimmerDef a;
  a.position = Vec3(-500, 0, 0);
  a.heading_deg = 30;
  a.speed_delta = 0.2;
  a.schedule = {sim::ScheduleEntry{}};
  SwimmerDef b;
  b.position = Vec3(500, 10, 0);
  b.fish = std::make_shared<const sim::FishDef>(sim::DefaultFishDef());
  b.fish_file = "some.yaml";
  sc.swimmers = {a, b};
  sc.school = Box(5, {200, 40, 200});
  const auto fish = LayOutOrFail(sc);
  ASSERT_EQ(fish.size(), 7u);
  EXPECT_EQ(fish[0].position, a.position);
  EXPECT_EQ(fish[0].heading_deg, 30);
  EXPECT_EQ(fish[0].speed_delta, 0.2);
  EXPECT_EQ(fish[0].schedule.size(), 1u);
  EXPECT_EQ(fish[1].fish, b.fish);
  EXPECT_EQ(fish[1].fish_file, "some.yaml");
  for (size_t k = 2; k < fish.size(); ++k) {
    EXPECT_EQ(fish[k].fish, nullptr);
    EXPECT_TRUE(fish[k].position.has_value());
    EXPECT_TRUE(fish[k].schedule.empty());
  }
}

TEST(LayOut, PositionIsTheCentreOfMassAndHeadingTheYaw) {
  const sim::FishModel model = ModelOf(sim::DefaultFishDef());
  for (double heading : {0.0, 30.0, -75.0, 135.0, 200.0, -330.0}) {
    SwimmerDef s;
    s.position = Vec3(12.5, -3, 40);
    s.heading_deg = heading;
    const sim::FishState state = Pose(model, s);
    EXPECT_LT((sim::CenterOfMass(model, state) - *s.position).norm(), 1e-12);
    const double yaw = sim::ComputeAttitude(sim::ComputeBodyFrame(model, state)).yaw;
    EXPECT_NEAR(sim::AngleStep(heading * kPi / 180, yaw), 0.0, 1e-12) << heading;
  }
}

TEST(LayOut, NoPositionKeepsTheFishFilesCentreOfMass) {
  const sim::FishModel model = ModelOf(sim::DefaultFishDef());
  SwimmerDef s;
  s.heading_deg = 90;
  const sim::FishState state = Pose(model, s);
  const Vec3 rest = sim::CenterOfMass(model, sim::RestState(model));
  EXPECT_LT((sim::CenterOfMass(model, state) - rest).norm(), 1e-12);
}

// Fish A lies along x at the origin; fish B, 21 units to A's left (-z), turned left by 90 degrees
// points its nose away from A and reaches A with its tail; turned right, the reverse. The body's
// centre of mass is 10.85 behind the nose and 15.15 ahead of the tail tip, radius 4.24, so only
// the left turn overlaps: the layout must turn the way heading_deg is documented.
TEST(LayOut, HeadingTurnsTheCapsuleLeftPositive) {
  const sim::FishModel model = ModelOf(sim::DefaultFishDef());
  for (double heading : {90.0, -90.0}) {
    ScenarioDef sc = DefaultScenario();
    SwimmerDef a, b;
    a.position = Vec3::Zero();
    b.position = Vec3(0, 0, -21);
    b.heading_deg = heading;
    sc.swimmers = {a, b};
    const double gap = Gap(CapsuleOf(model, Pose(model, a)), CapsuleOf(model, Pose(model, b)));
    auto r = LayOutSwimmers(sc);
    if (heading > 0) {
      ASSERT_LT(gap, 0.0);
      ASSERT_FALSE(r.ok());
      EXPECT_EQ(r.error().message.rfind("swimmers[1] overlaps swimmers[0]", 0), 0u)
          << r.error().message;
    } else {
      ASSERT_GT(gap, 0.0);
      EXPECT_TRUE(r.ok()) << r.error().message;
    }
  }
}

TEST(LayOut, OverlappingSwimmersAreRefusedNamingBoth) {
  ScenarioDef sc = DefaultScenario();
  SwimmerDef far;
  far.position = Vec3(1000, 0, 0);
  sc.swimmers = {SwimmerDef{}, far, SwimmerDef{}};  // 0 and 2 both in the fish file's pose
  auto r = LayOutSwimmers(sc);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind("swimmers[2] overlaps swimmers[0]: ", 0), 0u)
      << r.error().message;
}

struct SchoolCase {
  SchoolShape shape;
  int count;
  double clearance;
};

class SchoolLayout : public ::testing::TestWithParam<SchoolCase> {};

TEST_P(SchoolLayout, NoOverlapEveryCentreInsideSpreadsRespected) {
  const SchoolCase c = GetParam();
  ScenarioDef sc = DefaultScenario();
  SchoolDef s;
  s.count = c.count;
  s.shape = c.shape;
  s.center = Vec3(100, -20, 50);
  // About 20 body volumes of space per fish: dense enough that rejections happen.
  const double volume = 20.0 * 26 * 6 * 6 * c.count;
  if (c.shape == SchoolShape::kBox) {
    const double side = std::cbrt(volume / 0.2);
    s.size = Vec3(side, 0.2 * side, side);
  } else {
    s.radius = std::cbrt(volume * 3 / (4 * kPi));
  }
  s.heading_deg = 40;
  s.heading_spread_deg = 25;
  s.speed_spread = 0.15;
  s.clearance = c.clearance;
  s.seed = 7;
  sc.school = s;
  const auto fish = LayOutOrFail(sc);
  ASSERT_EQ(fish.size(), static_cast<size_t>(c.count));
  ExpectNoOverlap(sc, fish, c.clearance);
  double lo_h = 1e9, hi_h = -1e9, lo_v = 1e9, hi_v = -1e9;
  for (const SwimmerDef& f : fish) {
    ASSERT_TRUE(f.position.has_value());
    const Vec3 d = *f.position - s.center;
    if (c.shape == SchoolShape::kBox)
      EXPECT_TRUE((d.cwiseAbs() - 0.5 * s.size).maxCoeff() <= 0) << d.transpose();
    else
      EXPECT_LE(d.norm(), s.radius);
    lo_h = std::min(lo_h, f.heading_deg);
    hi_h = std::max(hi_h, f.heading_deg);
    lo_v = std::min(lo_v, f.speed_delta);
    hi_v = std::max(hi_v, f.speed_delta);
  }
  // Within the spreads, and spread over most of them.
  EXPECT_GE(lo_h, 40 - 25.0);
  EXPECT_LE(hi_h, 40 + 25.0);
  EXPECT_GT(hi_h - lo_h, 0.8 * 50);
  EXPECT_GE(lo_v, -0.15);
  EXPECT_LE(hi_v, 0.15);
  EXPECT_GT(hi_v - lo_v, 0.8 * 0.3);
}

INSTANTIATE_TEST_SUITE_P(BoxAndSphere, SchoolLayout,
                         ::testing::Values(SchoolCase{SchoolShape::kBox, 100, 0.0},
                                           SchoolCase{SchoolShape::kBox, 2000, 0.0},
                                           SchoolCase{SchoolShape::kSphere, 100, 2.0},
                                           SchoolCase{SchoolShape::kSphere, 2000, 0.0}),
                         [](const auto& p) {
                           return std::string(p.param.shape == SchoolShape::kBox ? "Box"
                                                                                 : "Sphere") +
                                  std::to_string(p.param.count);
                         });

TEST(LayOut, SchoolKeepsClearOfTheSwimmers) {
  ScenarioDef sc = DefaultScenario();
  for (int k = 0; k < 10; ++k) {
    SwimmerDef s;
    s.position = Vec3(30.0 * k - 135, 0, 0);
    s.heading_deg = 90;
    sc.swimmers.push_back(s);
  }
  sc.school = Box(150, {300, 20, 300});
  const auto fish = LayOutOrFail(sc);
  ASSERT_EQ(fish.size(), 160u);
  ExpectNoOverlap(sc, fish, 0.0);
}

TEST(LayOut, NoSpreadGivesTheMeanHeadingAndNoSpeedDelta) {
  ScenarioDef sc = DefaultScenario();
  sc.school = Box(50, {300, 50, 300});
  sc.school->heading_deg = -60;
  for (const SwimmerDef& f : LayOutOrFail(sc)) {
    EXPECT_EQ(f.heading_deg, -60.0);
    EXPECT_EQ(f.speed_delta, 0.0);
  }
}

bool SameLayout(const std::vector<SwimmerDef>& a, const std::vector<SwimmerDef>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].position != b[k].position || a[k].heading_deg != b[k].heading_deg ||
        a[k].speed_delta != b[k].speed_delta)
      return false;
  return true;
}

TEST(LayOut, SameSeedSameLayoutOtherSeedOtherLayout) {
  ScenarioDef sc = DefaultScenario();
  sc.school = Box(300, {400, 60, 400});
  sc.school->heading_spread_deg = 30;
  sc.school->speed_spread = 0.1;
  sc.school->seed = 42;
  const auto a = LayOutOrFail(sc);
  const auto b = LayOutOrFail(sc);
  EXPECT_TRUE(SameLayout(a, b));
  sc.school->seed = 43;
  const auto c = LayOutOrFail(sc);
  ASSERT_EQ(c.size(), a.size());
  int same = 0;
  for (size_t k = 0; k < a.size(); ++k) same += a[k].position == c[k].position;
  EXPECT_EQ(same, 0);
}

TEST(LayOut, ImpossibleSchoolIsRefusedWithTheFix) {
  ScenarioDef sc = DefaultScenario();
  sc.school = Box(2, {1, 1, 1});  // the second fish's centre is always within a body of the first
  auto r = LayOutSwimmers(sc);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "school: cannot place fish 2 of 2 without overlap in a box of 1 x 1 x 1 length units "
            "after 1000 tries; make the box larger or count smaller");
  sc.school->shape = SchoolShape::kSphere;
  sc.school->radius = 100;
  sc.school->count = 2000;
  sc.school->clearance = 3;
  r = LayOutSwimmers(sc);
  ASSERT_FALSE(r.ok());
  const std::string& m = r.error().message;
  EXPECT_EQ(m.rfind("school: cannot place fish ", 0), 0u) << m;
  EXPECT_NE(m.find(" of 2000 without overlap with clearance 3 length units in a sphere of radius "
                   "100 length units after 1000 tries; make the sphere larger or count smaller "
                   "(or clearance smaller)"),
            std::string::npos)
      << m;
}

TEST(LayOut, HandMadeSchoolOutOfRangeIsRefused) {
  ScenarioDef sc = DefaultScenario();
  sc.school = Box(0, {100, 100, 100});
  auto r = LayOutSwimmers(sc);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "school: count must be in [1, 100000] (got 0)");
  sc.school = Box(10, {100, 0, 100});
  r = LayOutSwimmers(sc);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "school: a box's size must be finite and > 0 along x, y and z");
}

// Not a timing assertion (docs/architecture.md section 7): the figure is printed for
// docs/decisions.md.
TEST(LayOut, TenThousandFish) {
  ScenarioDef sc = DefaultScenario();
  sc.school = Box(10000, {1200, 240, 1200});  // 46 x 9 x 46 body lengths, 30 body volumes each
  sc.school->heading_spread_deg = 180;
  const auto start = std::chrono::steady_clock::now();
  const auto fish = LayOutOrFail(sc);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(fish.size(), 10000u);
  std::cout << "10000 fish laid out in " << ms << " ms\n";
  RecordProperty("layout_10000_ms", std::to_string(ms));
}

}  // namespace
}  // namespace fish::config
