// Topology, geometry and validation of FishDef -> FishModel (sim/src/model.cpp).

#include "fish/sim/model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "fish/sim/default_fish.h"
#include "fish/sim/face_geometry.h"
#include "test_fish.h"

namespace fish::sim {
namespace {

using testing::DefaultModel;

NodeMatrix RestMatrix(const FishModel& m) {
  NodeMatrix x(m.num_nodes(), 3);
  for (int i = 0; i < m.num_nodes(); ++i) x.row(i) = m.rest_positions[i].transpose();
  return x;
}

// Solid angle of triangle (a, b, c) seen from p (Van Oosterom & Strackee 1983).
double SolidAngle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ra = a - p, rb = b - p, rc = c - p;
  const double la = ra.norm(), lb = rb.norm(), lc = rc.norm();
  const double num = ra.dot(rb.cross(rc));
  const double den = la * lb * lc + ra.dot(rb) * lc + ra.dot(rc) * lb + rb.dot(rc) * la;
  return 2.0 * std::atan2(num, den);
}

// Generalised winding number of the skin around p: 1 inside, 0 outside.
double WindingNumber(const FishModel& m, const NodeMatrix& x, const Vec3& p) {
  double omega = 0;
  for (const Face& f : m.faces) {
    const Vec3 c0 = x.row(f.corners[0]), c1 = x.row(f.corners[1]), c2 = x.row(f.corners[2]);
    omega += SolidAngle(p, c0, c1, c2);
    if (f.num_corners == 4) omega += SolidAngle(p, c0, c2, x.row(f.corners[3]).transpose());
  }
  return omega / (4 * std::numbers::pi);
}

TEST(ModelTopology, DefaultFishHasTheSectionMCounts) {
  const FishModel m = DefaultModel();
  EXPECT_EQ(m.num_nodes(), 23);
  EXPECT_EQ(m.num_units(), 91);
  EXPECT_EQ(m.CountUnits(UnitClass::kCross), 46);
  EXPECT_EQ(m.CountUnits(UnitClass::kOther), 33);
  EXPECT_EQ(m.CountUnits(UnitClass::kMuscle), 12);
  EXPECT_EQ(m.muscles.size(), 12u);
  for (int s = 0; s < kNumMuscleSegments; ++s) {
    EXPECT_EQ(m.CountMuscles(s, Side::kLeft), 2) << "segment " << s;
    EXPECT_EQ(m.CountMuscles(s, Side::kRight), 2) << "segment " << s;
  }
  EXPECT_EQ(m.faces.size(), 24u);
  int triangles = 0;
  for (const Face& f : m.faces) triangles += f.num_corners == 3;
  EXPECT_EQ(triangles, 6);  // four at the head, two at the tail
  EXPECT_EQ(m.half_bandwidth, 7);
  EXPECT_NEAR(m.total_mass, 107.03, 1e-9);
  EXPECT_DOUBLE_EQ(m.body_length, 26.0);
}

TEST(ModelTopology, ClassConstantsAreSectionM) {
  const FishModel m = DefaultModel();
  for (const Unit& u : m.units) {
    const double c = u.unit_class == UnitClass::kCross    ? 38
                     : u.unit_class == UnitClass::kMuscle ? 28
                                                          : 30;
    EXPECT_EQ(u.stiffness, c);
    EXPECT_EQ(u.damping, 0.1);
  }
}

TEST(ModelTopology, EveryFaceNormalPointsOutwardAtRest) {
  const FishModel m = DefaultModel();
  const NodeMatrix x = RestMatrix(m);
  for (size_t f = 0; f < m.faces.size(); ++f) {
    const Vec3 n = FaceAreaVector(x, m.faces[f]).normalized();
    const Vec3 c = FaceMean(x, m.faces[f]);
    const double eps = 1e-3 * m.body_length;
    EXPECT_NEAR(WindingNumber(m, x, c + eps * n), 0.0, 1e-6) << "face " << f << " outside";
    EXPECT_NEAR(WindingNumber(m, x, c - eps * n), 1.0, 1e-6) << "face " << f << " inside";
  }
}

TEST(ModelTopology, MusclesLieOnTheirSide) {
  const FishModel m = DefaultModel();
  for (const Muscle& mu : m.muscles) {
    const Unit& u = m.units[mu.unit];
    const double z = 0.5 * (m.rest_positions[u.i].z() + m.rest_positions[u.j].z());
    // The fish's left is -z.
    if (mu.side == Side::kLeft) {
      EXPECT_LT(z, 0) << "unit " << mu.unit;
    } else {
      EXPECT_GT(z, 0) << "unit " << mu.unit;
    }
    EXPECT_DOUBLE_EQ(mu.contracted_length, 0.75 * mu.relaxed_length);
  }
}

TEST(ModelTopology, RestLengthsAreTheRestDistances) {
  const FishModel m = DefaultModel();
  for (const Unit& u : m.units)
    EXPECT_DOUBLE_EQ(u.rest_length, (m.rest_positions[u.j] - m.rest_positions[u.i]).norm());
  EXPECT_DOUBLE_EQ(m.units[0].rest_length, std::sqrt(25.0 + 4 + 4));  // nose to ring 1
}

TEST(ModelBuild, BodyLengthScalesGeometryAboutTheNose) {
  FishDef def = DefaultFishDef();
  def.body_length = 1.0;
  auto m = BuildModel(def);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const FishModel base = DefaultModel();
  EXPECT_DOUBLE_EQ(m.value().body_length, 1.0);
  for (int u = 0; u < base.num_units(); ++u)
    EXPECT_NEAR(m.value().units[u].rest_length, base.units[u].rest_length / 26.0, 1e-15);
  EXPECT_EQ(m.value().rest_positions[0], base.rest_positions[0]);
  EXPECT_DOUBLE_EQ(m.value().total_mass, base.total_mass);
}

TEST(ModelBuild, ClassConstantsAndPerUnitOverrides) {
  FishDef def = DefaultFishDef();
  def.class_constants[static_cast<int>(UnitClass::kCross)] = {100.0, 0.5};
  def.units[5].stiffness = 7.0;
  def.units[5].damping = 0.01;
  auto m = BuildModel(def);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.value().units[5].stiffness, 7.0);
  EXPECT_EQ(m.value().units[5].damping, 0.01);
  for (int u = 0; u < m.value().num_units(); ++u)
    if (u != 5 && m.value().units[u].unit_class == UnitClass::kCross) {
      EXPECT_EQ(m.value().units[u].stiffness, 100.0);
      EXPECT_EQ(m.value().units[u].damping, 0.5);
    }
}

TEST(ModelBuild, BandSlotsAddressTheLowerTriangleForRingClosingUnits) {
  const FishModel m = DefaultModel();
  const int w = m.half_bandwidth;
  for (int u = 0; u < m.num_units(); ++u) {
    const Unit& unit = m.units[u];
    const int hi = std::max(unit.i, unit.j), lo = std::min(unit.i, unit.j);
    EXPECT_EQ(m.band_slots[u].ij, hi * (w + 1) + (lo - hi + w)) << "unit " << u;
    EXPECT_EQ(m.band_slots[u].ii, unit.i * (w + 1) + w);
  }
  // Section b's ring-closing edges (b+3, b) have i > j.
  EXPECT_EQ(m.units[7].i, 4);
  EXPECT_EQ(m.units[7].j, 1);
}

// Each invalid definition is rejected with a message naming the element.
struct BadDefCase {
  const char* name;
  void (*mutate)(FishDef&);
  const char* expected;
};

class ModelValidation : public ::testing::TestWithParam<BadDefCase> {};

TEST_P(ModelValidation, RejectsAndNamesTheElement) {
  FishDef def = DefaultFishDef();
  GetParam().mutate(def);
  auto m = BuildModel(def);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find(GetParam().expected), std::string::npos) << m.error().message;
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();

INSTANTIATE_TEST_SUITE_P(
    BadDefinitions, ModelValidation,
    ::testing::Values(
        BadDefCase{"ZeroMass", [](FishDef& d) { d.nodes[3].mass = 0; }, "node 3: mass must be > 0"},
        BadDefCase{"NegativeMass", [](FishDef& d) { d.nodes[7].mass = -1; }, "node 7: mass"},
        BadDefCase{"NaNMass", [](FishDef& d) { d.nodes[2].mass = kNaN; }, "node 2: mass"},
        BadDefCase{"NaNPosition", [](FishDef& d) { d.nodes[4].position[1] = kNaN; },
                   "node 4: position must be finite"},
        BadDefCase{"SameEnds", [](FishDef& d) { d.units[10].j = d.units[10].i; },
                   "unit 10: both ends are node"},
        BadDefCase{"IndexOutOfRange", [](FishDef& d) { d.units[3].j = 23; },
                   "unit 3: node index out of range"},
        BadDefCase{"NegativeIndex", [](FishDef& d) { d.units[0].i = -1; }, "unit 0: node index"},
        BadDefCase{"ZeroLength", [](FishDef& d) { d.nodes[22].position = d.nodes[21].position; },
                   "rest length is 0"},
        BadDefCase{"DuplicateUnit", [](FishDef& d) { d.units.push_back(d.units[4]); },
                   "unit 91: duplicates"},
        BadDefCase{"NaNStiffness", [](FishDef& d) { d.units[12].stiffness = kNaN; },
                   "unit 12: stiffness"},
        BadDefCase{"NegativeDamping", [](FishDef& d) { d.units[13].damping = -0.1; },
                   "unit 13: damping"},
        BadDefCase{"NegativeClassStiffness",
                   [](FishDef& d) { d.class_constants[0].stiffness = -1; }, "class cross"},
        BadDefCase{"MuscleNotListed", [](FishDef& d) { d.muscles.pop_back(); },
                   "has class muscle but is not listed"},
        BadDefCase{"MuscleOnNonMuscleUnit", [](FishDef& d) { d.muscles[0].unit = 0; },
                   "muscle 0: unit 0 has class other"},
        BadDefCase{"MuscleSegmentOutOfRange", [](FishDef& d) { d.muscles[1].segment = 3; },
                   "muscle 1: segment"},
        BadDefCase{"MuscleGroupEmpty",
                   [](FishDef& d) {
                     for (auto& m : d.muscles)
                       if (m.segment == 2) m.side = Side::kRight;
                   },
                   "the back segment has no left muscle"},
        BadDefCase{"FaceInward",
                   [](FishDef& d) { std::swap(d.faces[6].corners[0], d.faces[6].corners[2]); },
                   "counter-clockwise"},
        BadDefCase{"AllFacesInward",
                   [](FishDef& d) {
                     for (auto& f : d.faces) std::reverse(f.corners.begin(), f.corners.end());
                   },
                   "normals point inward"},
        BadDefCase{"FaceMissing", [](FishDef& d) { d.faces.pop_back(); },
                   "the faces must close the body's skin"},
        BadDefCase{"FaceRepeatedCorner",
                   [](FishDef& d) { d.faces[5].corners[1] = d.faces[5].corners[0]; },
                   "face 5: corner"},
        BadDefCase{"FaceCornerOutOfRange", [](FishDef& d) { d.faces[2].corners[0] = 99; },
                   "face 2: corner 99 is out of range"},
        BadDefCase{"ContractedRatio", [](FishDef& d) { d.contracted_ratio = 1.5; },
                   "contracted_ratio"},
        BadDefCase{"FastContractedRatioAboveTheSlowOne",
                   [](FishDef& d) { d.fast_contracted_ratio = 0.8; },
                   "fast_contracted_ratio must be in (0, contracted_ratio = 0.75]"},
        BadDefCase{"BodyLength", [](FishDef& d) { d.body_length = -2; }, "body_length"},
        BadDefCase{"RingOutOfRange", [](FishDef& d) { d.rings[1][2] = 40; }, "ring 1: node 40"},
        BadDefCase{"TailOutOfRange", [](FishDef& d) { d.tail[1] = 23; }, "tail: node 23"}),
    [](const ::testing::TestParamInfo<BadDefCase>& param_info) { return param_info.param.name; });

}  // namespace
}  // namespace fish::sim
