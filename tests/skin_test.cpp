// The display skin (render/surface): Bernstein basis, the twelve patches, shared boundaries,
// outward normals, distance to the nodes, tessellation counts, rigid motion; the level of detail
// of many skins (skin_lod.h) and the camera helpers that feed it (camera.h).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <numbers>

#include "fish/render/bezier.h"
#include "fish/render/camera.h"
#include "fish/render/skin_layout.h"
#include "fish/render/skin_lod.h"
#include "fish/render/skin_mesh.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"
#include "test_fish.h"

namespace fish::render {
namespace {

using sim::NodeMatrix;

NodeMatrix RestNodes(const sim::FishModel& m) { return sim::RestState(m).positions; }

// The default fish after swimming 3 s at 1 Hz, full depth: a strongly bent body.
NodeMatrix SwimmingNodes(const sim::FishModel& m) {
  sim::FishState s = sim::RestState(m);
  sim::Workspace ws(m);
  sim::StepParams params;
  sim::SineDrive drive;
  drive.depth = 1.0;
  while (s.time < 3.0) {
    const sim::StepStatus st = sim::Step(m, params, sim::SineDriveCommand(drive, s.time), s, ws);
    EXPECT_TRUE(st.ok());
    if (!st.ok()) break;
  }
  return s.positions;
}

const PatchLayout& Patch(const SkinLayout& l, const std::string& name) {
  for (const PatchLayout& p : l.patches)
    if (p.name == name) return p;
  ADD_FAILURE() << "no patch " << name;
  return l.patches.front();
}

TEST(Bernstein, PartitionOfUnityAndDerivatives) {
  for (int n = 0; n <= 6; ++n)
    for (double t : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      double b[8], db[8];
      BernsteinAll(n, t, b, db);
      double sum = 0, dsum = 0;
      for (int i = 0; i <= n; ++i) {
        EXPECT_NEAR(b[i], Bernstein(n, i, t), 1e-15) << n << " " << i << " " << t;
        sum += b[i];
        dsum += db[i];
        // Central difference of the closed form.
        const double h = 1e-6;
        if (t > h && t < 1 - h) {
          EXPECT_NEAR(db[i], (Bernstein(n, i, t + h) - Bernstein(n, i, t - h)) / (2 * h), 1e-8);
        }
      }
      EXPECT_NEAR(sum, 1.0, 1e-15);
      EXPECT_NEAR(dsum, 0.0, 1e-13);
    }
}

TEST(Bezier, BilinearPatchIsReproduced) {
  // Control points of a plane's affine map reproduce it (linear precision of Bernstein).
  BezierPatch p;
  p.rows = 3;
  p.cols = 4;
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 4; ++k) p.points.push_back(Vec3(k / 3.0, 2.0 * j / 2.0, 0.5));
  const PatchSample s = Evaluate(p, 0.3, 0.6);
  EXPECT_NEAR((s.p - Vec3(0.3, 1.2, 0.5)).norm(), 0, 1e-15);
  EXPECT_NEAR((s.pu - Vec3(1, 0, 0)).norm(), 0, 1e-14);
  EXPECT_NEAR((s.pv - Vec3(0, 2, 0)).norm(), 0, 1e-14);
}

TEST(SkinLayout, TwelvePatchesWithAffineWeights) {
  const sim::FishModel m = sim::testing::DefaultModel();
  const auto l = BuildSkinLayout(m);
  ASSERT_TRUE(l.ok()) << l.error().message;
  ASSERT_EQ(l.value().patches.size(), 12u);
  int body = 0, fins = 0;
  for (const PatchLayout& p : l.value().patches) {
    EXPECT_EQ(p.weights.rows(), p.rows * p.cols);
    EXPECT_EQ(p.weights.cols(), 23);
    EXPECT_EQ(p.cols, 4) << p.name;
    EXPECT_EQ(p.rows, p.kind == PatchKind::kBody ? 7 : 4) << p.name;
    for (Eigen::Index r = 0; r < p.weights.rows(); ++r)
      EXPECT_NEAR(p.weights.row(r).sum(), 1.0, 1e-14) << p.name << " control point " << r;
    (p.kind == PatchKind::kBody ? body : fins)++;
  }
  EXPECT_EQ(body, 6);
  EXPECT_EQ(fins, 6);
}

TEST(SkinLayout, TooFewRingsIsAnError) {
  sim::FishModel m = sim::testing::DefaultModel();
  m.rings.resize(2);
  const auto l = BuildSkinLayout(m);
  ASSERT_FALSE(l.ok());
  EXPECT_NE(l.error().message.find("at least 3 rings"), std::string::npos);
}

// Largest distance between two patch edges sampled at 201 points (same parameter direction).
double EdgeGap(const BezierPatch& a, bool a_u_const, double a_at, const BezierPatch& b,
               bool b_u_const, double b_at) {
  double gap = 0;
  for (int i = 0; i <= 200; ++i) {
    const double t = i / 200.0;
    const Vec3 pa = a_u_const ? Evaluate(a, a_at, t).p : Evaluate(a, t, a_at).p;
    const Vec3 pb = b_u_const ? Evaluate(b, b_at, t).p : Evaluate(b, t, b_at).p;
    gap = std::max(gap, (pa - pb).norm());
  }
  return gap;
}

void ExpectSharedBoundaries(const sim::FishModel& m, const NodeMatrix& nodes) {
  const SkinLayout l = BuildSkinLayout(m).value();
  std::map<std::string, BezierPatch> net;
  for (const PatchLayout& p : l.patches) net[p.name] = ControlNet(p, nodes);
  const double tol = 1e-9 * m.body_length;
  // Along the body: head -> body -> tail -> caudal fin, each side (v = 1 edge to v = 0 edge).
  for (const char* side : {"left", "right"}) {
    const std::string s = side;
    EXPECT_LT(EdgeGap(net["head_" + s], false, 1, net["body_" + s], false, 0), tol) << s;
    EXPECT_LT(EdgeGap(net["body_" + s], false, 1, net["tail_" + s], false, 0), tol) << s;
    EXPECT_LT(EdgeGap(net["tail_" + s], false, 1, net["caudal_" + s], false, 0), tol) << s;
  }
  // Left to right: the top (u = 0) and bottom (u = 1) midlines, and the caudal trailing edge.
  for (const char* part : {"head", "body", "tail", "caudal"}) {
    const std::string p = part;
    EXPECT_LT(EdgeGap(net[p + "_left"], true, 0, net[p + "_right"], true, 0), tol) << p;
    EXPECT_LT(EdgeGap(net[p + "_left"], true, 1, net[p + "_right"], true, 1), tol) << p;
  }
  EXPECT_LT(EdgeGap(net["caudal_left"], false, 1, net["caudal_right"], false, 1), tol);
}

TEST(SkinLayout, NeighbouringPatchesShareTheirBoundaryAtRest) {
  const sim::FishModel m = sim::testing::DefaultModel();
  ExpectSharedBoundaries(m, RestNodes(m));
}

TEST(SkinLayout, NeighbouringPatchesShareTheirBoundaryWhileSwimming) {
  const sim::FishModel m = sim::testing::DefaultModel();
  ExpectSharedBoundaries(m, SwimmingNodes(m));
}

TEST(SkinLayout, BodyIsTangentContinuousAcrossJoins) {
  // Where head meets body and body meets tail, dP/dv of the two patches are parallel.
  const sim::FishModel m = sim::testing::DefaultModel();
  const SkinLayout l = BuildSkinLayout(m).value();
  const NodeMatrix x = SwimmingNodes(m);
  for (auto [a, b] : {std::pair{"head_left", "body_left"}, std::pair{"body_right", "tail_right"}})
    for (double u : {0.0, 0.3, 0.5, 1.0}) {
      const Vec3 ta = Evaluate(ControlNet(Patch(l, a), x), u, 1.0).pv.normalized();
      const Vec3 tb = Evaluate(ControlNet(Patch(l, b), x), u, 0.0).pv.normalized();
      EXPECT_GT(ta.dot(tb), 1 - 1e-12) << a << " u " << u;
    }
}

// Normals of the body and caudal patches point away from the section's axis point (the mean of
// the patch's top and bottom edges at the same v); fin normals are consistent across the patch.
void ExpectOutwardNormals(const sim::FishModel& m, const NodeMatrix& nodes) {
  const SkinLayout l = BuildSkinLayout(m).value();
  const SkinTessellator tess(l, RestNodes(m));
  SkinMesh mesh;
  tess.Update(nodes, &mesh);
  const int nu = tess.steps_u() + 1, nv = tess.steps_v() + 1;
  for (size_t p = 0; p < l.patches.size(); ++p) {
    const SkinMesh::Range& r = mesh.ranges[p];
    auto pos = [&](int i, int j) {
      const size_t v = static_cast<size_t>(r.first_vertex + j * nu + i);
      return Vec3(mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]);
    };
    auto nrm = [&](int i, int j) {
      const size_t v = static_cast<size_t>(r.first_vertex + j * nu + i);
      return Vec3(mesh.normals[3 * v], mesh.normals[3 * v + 1], mesh.normals[3 * v + 2]);
    };
    int bad = 0;
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        EXPECT_NEAR(nrm(i, j).norm(), 1.0, 1e-6);
        if (r.kind == PatchKind::kFin) {
          if (i > 0 && nrm(i, j).dot(nrm(i - 1, j)) <= 0) ++bad;
          if (j > 0 && nrm(i, j).dot(nrm(i, j - 1)) <= 0) ++bad;
          continue;
        }
        // Skip the degenerate ends (the midlines, the nose pole, the caudal's trailing edge).
        if (i == 0 || i == nu - 1) continue;
        if (r.kind == PatchKind::kCaudal) {
          // A thin sheet pair: each side's normal points away from the other side.
          if (j == nv - 1) continue;
          const SkinMesh::Range& other = mesh.ranges[p ^ 1];
          const size_t v = static_cast<size_t>(other.first_vertex + j * nu + i);
          const Vec3 mirror(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                            mesh.positions[3 * v + 2]);
          if (nrm(i, j).dot(pos(i, j) - mirror) <= 0) ++bad;
          continue;
        }
        if (l.patches[p].name.rfind("head", 0) == 0 && j == 0) continue;
        const Vec3 axis = 0.5 * (pos(0, j) + pos(nu - 1, j));
        if (nrm(i, j).dot(pos(i, j) - axis) <= 0) ++bad;
      }
    EXPECT_EQ(bad, 0) << l.patches[p].name;
  }
}

TEST(SkinMesh, NormalsPointOutwardAtRest) {
  const sim::FishModel m = sim::testing::DefaultModel();
  ExpectOutwardNormals(m, RestNodes(m));
}

TEST(SkinMesh, NormalsPointOutwardWhileSwimming) {
  const sim::FishModel m = sim::testing::DefaultModel();
  ExpectOutwardNormals(m, SwimmingNodes(m));
}

// Distance from every node to the nearest skin vertex (body and caudal patches), over the
// body length: docs/display.md documents the bound.
double WorstNodeDistance(const sim::FishModel& m, const NodeMatrix& nodes) {
  const SkinTessellator tess(BuildSkinLayout(m).value(), RestNodes(m), 40, 40);
  SkinMesh mesh;
  tess.Update(nodes, &mesh);
  double worst = 0;
  for (Eigen::Index n = 0; n < nodes.rows(); ++n) {
    double best = 1e300;
    for (const SkinMesh::Range& r : mesh.ranges) {
      if (r.kind == PatchKind::kFin) continue;
      for (int v = r.first_vertex; v < r.first_vertex + r.num_vertices; ++v) {
        const size_t k = static_cast<size_t>(3 * v);
        const Vec3 p(mesh.positions[k], mesh.positions[k + 1], mesh.positions[k + 2]);
        best = std::min(best, (p - nodes.row(n).transpose()).norm());
      }
    }
    worst = std::max(worst, best);
  }
  return worst / m.body_length;
}

TEST(SkinMesh, SkinStaysNearEveryNode) {
  const sim::FishModel m = sim::testing::DefaultModel();
  // The skin passes through the nose, the tail tips and near the face midlines; the corners of
  // the square rings lie outside the rounded sections: worst at ring 2, 0.059 L at rest (36 %
  // of its half-diagonal; docs/display.md, "The skin").
  const double rest = WorstNodeDistance(m, RestNodes(m));
  const double swimming = WorstNodeDistance(m, SwimmingNodes(m));
  RecordProperty("rest_distance_bl", std::to_string(rest));
  RecordProperty("swimming_distance_bl", std::to_string(swimming));
  EXPECT_LT(rest, 0.065);
  EXPECT_LT(swimming, 0.065);
  EXPECT_GT(rest, 0.0);
}

TEST(SkinMesh, TessellationCounts) {
  const sim::FishModel m = sim::testing::DefaultModel();
  for (auto [su, sv] : {std::pair{20, 20}, std::pair{8, 5}, std::pair{1, 1}}) {
    const SkinTessellator tess(BuildSkinLayout(m).value(), RestNodes(m), su, sv);
    SkinMesh mesh;
    tess.Update(RestNodes(m), &mesh);
    EXPECT_EQ(mesh.num_vertices(), 12 * (su + 1) * (sv + 1));
    EXPECT_EQ(mesh.indices.size(), static_cast<size_t>(12 * 6 * su * sv));
    EXPECT_EQ(mesh.uvs.size(), static_cast<size_t>(2 * mesh.num_vertices()));
    for (float t : mesh.uvs) {
      EXPECT_GE(t, 0.0f);
      EXPECT_LE(t, 1.0f);
    }
  }
}

TEST(SkinMesh, OneMeshServesSeveralLevelsOfDetail) {
  // The display re-uses a fish's mesh when its tessellation changes from frame to frame: the
  // triangles must be those of the tessellator last used, the same as a fresh mesh's.
  const sim::FishModel m = sim::testing::DefaultModel();
  const SkinLayout layout = BuildSkinLayout(m).value();
  const NodeMatrix nodes = SwimmingNodes(m);
  SkinMesh reused;
  for (auto [su, sv] : {std::pair{20, 20}, std::pair{4, 4}, std::pair{8, 5}, std::pair{5, 8},
                        std::pair{20, 20}, std::pair{3, 3}}) {
    const SkinTessellator tess(layout, RestNodes(m), su, sv);
    tess.Update(nodes, &reused);
    SkinMesh fresh;
    tess.Update(nodes, &fresh);
    EXPECT_EQ(reused.indices, fresh.indices) << su << "x" << sv;
    EXPECT_EQ(reused.positions, fresh.positions) << su << "x" << sv;
    EXPECT_EQ(reused.uvs, fresh.uvs) << su << "x" << sv;
    ASSERT_EQ(reused.ranges.size(), fresh.ranges.size());
    EXPECT_EQ(reused.ranges.back().first_index, fresh.ranges.back().first_index);
  }
}

TEST(SkinMesh, ClosedBodyHasPositiveVolumeNearTheFaceModels) {
  // Body and caudal patches close the skin: the divergence theorem over their triangles gives
  // the enclosed volume, positive when the winding is outward; rounded sections hold a bit
  // less than the faces' box-like segments.
  const sim::FishModel m = sim::testing::DefaultModel();
  const SkinTessellator tess(BuildSkinLayout(m).value(), RestNodes(m), 40, 40);
  SkinMesh mesh;
  tess.Update(RestNodes(m), &mesh);
  double volume = 0;
  for (const SkinMesh::Range& r : mesh.ranges) {
    if (r.kind == PatchKind::kFin) continue;
    for (int k = r.first_index; k < r.first_index + r.num_indices; k += 3) {
      Vec3 p[3];
      for (int c = 0; c < 3; ++c) {
        const size_t v = 3 * static_cast<size_t>(mesh.indices[static_cast<size_t>(k + c)]);
        p[c] = Vec3(mesh.positions[v], mesh.positions[v + 1], mesh.positions[v + 2]);
      }
      volume += p[0].dot(p[1].cross(p[2])) / 6.0;
    }
  }
  RecordProperty("volume_ratio", std::to_string(volume / m.skin_volume));
  EXPECT_GT(volume, 0.6 * m.skin_volume);
  EXPECT_LT(volume, 1.0 * m.skin_volume);
}

TEST(SkinMesh, MovesRigidlyWithARigidMotion) {
  const sim::FishModel m = sim::testing::DefaultModel();
  const SkinTessellator tess(BuildSkinLayout(m).value(), RestNodes(m));
  const NodeMatrix x = SwimmingNodes(m);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vec3(0.2, 1, -0.3).normalized()).matrix();
  const Vec3 shift(3, -1, 2);
  NodeMatrix y = x;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    y.row(i) = (r * x.row(i).transpose() + shift).transpose();
  SkinMesh a, b;
  tess.Update(x, &a);
  tess.Update(y, &b);
  double worst = 0, worst_n = 0;
  for (int v = 0; v < a.num_vertices(); ++v) {
    const size_t k = static_cast<size_t>(3 * v);
    const Vec3 pa(a.positions[k], a.positions[k + 1], a.positions[k + 2]);
    const Vec3 pb(b.positions[k], b.positions[k + 1], b.positions[k + 2]);
    const Vec3 na(a.normals[k], a.normals[k + 1], a.normals[k + 2]);
    const Vec3 nb(b.normals[k], b.normals[k + 1], b.normals[k + 2]);
    worst = std::max(worst, (r * pa + shift - pb).norm());
    worst_n = std::max(worst_n, (r * na - nb).norm());
  }
  EXPECT_LT(worst, 1e-5);  // float vertex storage
  EXPECT_LT(worst_n, 1e-4);
}

TEST(SkinLod, OneFishKeepsTheDefaultWhateverItsSize) {
  std::vector<int> steps;
  for (double px : {2.0, 50.0, 5000.0}) {
    ChooseTessellation({px}, 0, &steps);
    EXPECT_EQ(steps, std::vector<int>{kDefaultTessellation}) << px;
  }
  ChooseTessellation({-1.0}, 0, &steps);
  EXPECT_EQ(steps, std::vector<int>{0});  // out of view
}

TEST(SkinLod, SeveralFishGoBySizeOnScreen) {
  std::vector<int> steps;
  // ceil(px / 20) within [3, 20]; out of view: 0.
  ChooseTessellation({10.0, 61.0, 100.0, 395.0, 2000.0, -1.0}, 0, &steps);
  EXPECT_EQ(steps, (std::vector<int>{3, 4, 5, 20, 20, 0}));
}

TEST(SkinLod, TheBudgetScalesEveryLevelDown) {
  // 100 fish that would each get 20 steps: 960,000 triangles, so each is scaled by
  // sqrt(30000 / 960000) to floor(3.54) = 3 steps, and the frame stays within the budget.
  std::vector<int> steps;
  ChooseTessellation(std::vector<double>(100, 1000.0), 0, &steps);
  EXPECT_EQ(steps, std::vector<int>(100, 3));
  // One near fish and many far ones: the near one keeps the most detail.
  std::vector<double> px(50, 30.0);
  px[0] = 1000;
  ChooseTessellation(px, 0, &steps);
  int triangles = 0;
  for (int s : steps) triangles += SkinTriangles(s);
  EXPECT_LE(triangles, kTriangleBudget);
  EXPECT_GT(steps[0], 10);
  EXPECT_EQ(steps[1], kMinTessellation);
}

TEST(SkinLod, AGivenTessellationOverridesTheRule) {
  std::vector<int> steps;
  ChooseTessellation(std::vector<double>(100, 1000.0), 7, &steps);
  EXPECT_EQ(steps, std::vector<int>(100, 7));
  ChooseTessellation({5.0, -1.0}, 7, &steps);
  EXPECT_EQ(steps, (std::vector<int>{7, 0}));
}

TEST(Camera, FitDistanceShowsTheWholeSphere) {
  // 16:9: the vertical field of view (35 degrees) is the narrower: r / sin(17.5 deg).
  EXPECT_NEAR(FitDistance(10, 16.0 / 9, 35), 10 / std::sin(17.5 * std::numbers::pi / 180), 1e-9);
  // A tall viewport: the horizontal field is the narrower one.
  const double half_x = std::atan(0.5 * std::tan(17.5 * std::numbers::pi / 180));
  EXPECT_NEAR(FitDistance(10, 0.5, 35), 10 / std::sin(half_x), 1e-9);
  // At that distance the sphere's edges are in view and a sphere beside it is not.
  Camera c = ViewCamera(ViewMode::kSide, Vec3::Zero(), 0, 1, FitDistance(10, 16.0 / 9, 35));
  EXPECT_TRUE(SphereInView(c, 16.0 / 9, Vec3(0, 9.9, 0), 0.1));
  EXPECT_TRUE(SphereInView(c, 16.0 / 9, Vec3(17, 0, 0), 0.1));
  EXPECT_FALSE(SphereInView(c, 16.0 / 9, Vec3(60, 0, 0), 1));
  EXPECT_FALSE(SphereInView(c, 16.0 / 9, c.eye + (c.eye - c.target), 1));  // behind the eye
}

TEST(Camera, ProjectedSizeFallsWithDistance) {
  const Camera c = ViewCamera(ViewMode::kSide, Vec3::Zero(), 0, 1, 10);
  // A length at the target, 10 * sqrt(1 + 0.15^2) from the eye along the view axis, on 720
  // pixels with a 35 degree field: 360 / tan(17.5 deg) pixels per unit over that distance.
  const double z = 10 * std::sqrt(1 + 0.15 * 0.15);
  EXPECT_NEAR(ProjectedSizePx(c, 720, Vec3::Zero(), 1),
              360 / std::tan(17.5 * std::numbers::pi / 180) / z, 1e-9);
  EXPECT_NEAR(ProjectedSizePx(c, 720, c.eye + 2 * (c.target - c.eye), 1),
              0.5 * ProjectedSizePx(c, 720, Vec3::Zero(), 1), 1e-9);
}

}  // namespace
}  // namespace fish::render
