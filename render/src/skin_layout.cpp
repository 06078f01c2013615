#include "fish/render/skin_layout.h"

#include <cmath>

namespace fish::render {
namespace {

using Weights = Eigen::RowVectorXd;  // a point as weights over the nodes

constexpr double kSectionBulge = 4.0 / 3.0;  // inner control points of a half section
constexpr double kForkDepth = 0.5;           // caudal notch, fraction of the tail segment
constexpr int kBodyRows = 7;                 // control points along a body patch
constexpr int kCols = 4;                     // control points across every patch
constexpr int kFinRows = 4;                  // control points along a fin

// Ring corner order of RingDef: top-right, top-left, bottom-left, bottom-right.
enum Corner { kTR = 0, kTL = 1, kBL = 2, kBR = 3 };

// The stations along the body: 0 is the nose, k = 1..n ring k. Corner c of the cross-section at
// fractional station s, linearly interpolated between stations (the faces' straight edges).
class Stations {
 public:
  explicit Stations(const sim::FishModel& m) : m_(m), n_(static_cast<int>(m.rings.size())) {}

  int count() const { return n_; }

  Weights Node(int i) const {
    Weights w = Weights::Zero(static_cast<Eigen::Index>(m_.rest_positions.size()));
    w[i] = 1.0;
    return w;
  }
  Weights StationCorner(int k, int c) const {
    return k == 0 ? Node(m_.nose)
                  : Node(m_.rings[static_cast<size_t>(k - 1)][static_cast<size_t>(c)]);
  }
  Weights CornerAt(double s, int c) const {
    const int k0 = std::min(static_cast<int>(std::floor(s)), n_ - 1);
    const double t = s - k0;
    return (1.0 - t) * StationCorner(k0, c) + t * StationCorner(k0 + 1, c);
  }
  Weights Mid(double s, int a, int b) const { return 0.5 * (CornerAt(s, a) + CornerAt(s, b)); }
  Weights Center(double s) const {
    return 0.25 * (CornerAt(s, kTR) + CornerAt(s, kTL) + CornerAt(s, kBL) + CornerAt(s, kBR));
  }
  // The four u control points of a half cross-section, top midline to bottom midline.
  std::vector<Weights> HalfSection(double s, sim::Side side) const {
    const int top = side == sim::Side::kLeft ? kTL : kTR;
    const int bottom = side == sim::Side::kLeft ? kBL : kBR;
    const Weights mt = Mid(s, kTL, kTR);
    const Weights mb = Mid(s, kBL, kBR);
    return {mt, mt + kSectionBulge * (CornerAt(s, top) - mt),
            mb + kSectionBulge * (CornerAt(s, bottom) - mb), mb};
  }

 private:
  const sim::FishModel& m_;
  int n_;
};

// A patch under construction: rows of weight vectors.
struct Net {
  std::vector<std::vector<Weights>> rows;
};

PatchLayout MakePatch(const std::string& name, PatchKind kind, const Net& net, int num_nodes) {
  PatchLayout p;
  p.name = name;
  p.kind = kind;
  p.rows = static_cast<int>(net.rows.size());
  p.cols = static_cast<int>(net.rows.front().size());
  p.weights.resize(p.rows * p.cols, num_nodes);
  for (int j = 0; j < p.rows; ++j)
    for (int k = 0; k < p.cols; ++k)
      p.weights.row(j * p.cols + k) = net.rows[static_cast<size_t>(j)][static_cast<size_t>(k)];
  return p;
}

// The point of a patch at (u, v) as node weights (the Bernstein sum taken over weights).
Weights PointWeights(const PatchLayout& p, double u, double v) {
  double bu[kBodyRows], bv[kBodyRows];
  BernsteinAll(p.cols - 1, u, bu, nullptr);
  BernsteinAll(p.rows - 1, v, bv, nullptr);
  Weights w = Weights::Zero(p.weights.cols());
  for (int j = 0; j < p.rows; ++j)
    for (int k = 0; k < p.cols; ++k) w += bv[j] * bu[k] * p.weights.row(j * p.cols + k);
  return w;
}

// A body half patch over stations [s0, s1].
Net BodyNet(const Stations& st, double s0, double s1, sim::Side side) {
  Net net;
  for (int j = 0; j < kBodyRows; ++j)
    net.rows.push_back(st.HalfSection(s0 + (s1 - s0) * j / (kBodyRows - 1), side));
  return net;
}

// Puts the shared row of two body nets (a's last, b's first) on the chord between their
// neighbours, at the station fraction of the join: tangent-continuous across it.
void SmoothJoin(Net& a, Net& b, double step_a, double step_b) {
  const std::vector<Weights>& before = a.rows[a.rows.size() - 2];
  const std::vector<Weights>& after = b.rows[1];
  const double lambda = step_a / (step_a + step_b);
  for (size_t k = 0; k < before.size(); ++k) {
    const Weights j = (1.0 - lambda) * before[k] + lambda * after[k];
    a.rows.back()[k] = j;
    b.rows.front()[k] = j;
  }
}

// A 4 x 4 fin sheet: root row given, tip row = root + lift * up + sweep * back per column,
// inner rows on the straight lines between.
Net FinNet(const std::vector<Weights>& root, const std::vector<Weights>& up,
           const std::vector<Weights>& back, const double lift[4], const double sweep[4]) {
  Net net;
  net.rows.resize(kFinRows);
  for (int k = 0; k < kCols; ++k) {
    const Weights tip = root[static_cast<size_t>(k)] + lift[k] * up[static_cast<size_t>(k)] +
                        sweep[k] * back[static_cast<size_t>(k)];
    for (int j = 0; j < kFinRows; ++j) {
      const double t = static_cast<double>(j) / (kFinRows - 1);
      net.rows[static_cast<size_t>(j)].push_back((1.0 - t) * root[static_cast<size_t>(k)] +
                                                 t * tip);
    }
  }
  return net;
}

Vec3 Apply(const Weights& w, const std::vector<Vec3>& rest) {
  Vec3 p = Vec3::Zero();
  for (Eigen::Index i = 0; i < w.size(); ++i) p += w[i] * rest[static_cast<size_t>(i)];
  return p;
}

}  // namespace

BezierPatch ControlNet(const PatchLayout& patch, const sim::NodeMatrix& nodes) {
  BezierPatch b;
  b.rows = patch.rows;
  b.cols = patch.cols;
  const Eigen::Matrix<double, Eigen::Dynamic, 3> p = patch.weights * nodes;
  b.points.resize(static_cast<size_t>(p.rows()));
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    b.points[static_cast<size_t>(i)] = p.row(i).transpose();
  return b;
}

sim::Result<SkinLayout> BuildSkinLayout(const sim::FishModel& model) {
  const int n = static_cast<int>(model.rings.size());
  if (n < 3)
    return sim::Error{"the skin needs at least 3 rings (the fish has " + std::to_string(n) + ")"};
  const int num_nodes = static_cast<int>(model.rest_positions.size());
  const Stations st(model);
  const int head_end = std::max(1, static_cast<int>(std::lround(0.4 * n)));
  const int body_end = std::max(head_end + 1, static_cast<int>(std::lround(0.8 * n)));
  if (body_end >= n) return sim::Error{"the skin needs at least 3 rings"};

  SkinLayout layout;
  layout.num_nodes = num_nodes;
  const double step_head = static_cast<double>(head_end) / (kBodyRows - 1);
  const double step_body = static_cast<double>(body_end - head_end) / (kBodyRows - 1);
  const double step_tail = static_cast<double>(n - body_end) / (kBodyRows - 1);
  Net body_nets[2][3];
  for (sim::Side side : {sim::Side::kLeft, sim::Side::kRight}) {
    Net* nets = body_nets[static_cast<int>(side)];
    nets[0] = BodyNet(st, 0.0, head_end, side);
    nets[1] = BodyNet(st, head_end, body_end, side);
    nets[2] = BodyNet(st, body_end, n, side);
    SmoothJoin(nets[0], nets[1], step_head, step_body);
    SmoothJoin(nets[1], nets[2], step_body, step_tail);
  }
  const char* section_names[3] = {"head", "body", "tail"};
  for (int s = 0; s < 3; ++s)
    for (sim::Side side : {sim::Side::kLeft, sim::Side::kRight})
      layout.patches.push_back(MakePatch(std::string(section_names[s]) + "_" + sim::SideName(side),
                                         PatchKind::kBody, body_nets[static_cast<int>(side)][s],
                                         num_nodes));

  // Caudal fin: ring n's half section to the forked tail edge (top tip to bottom tip).
  const Weights top = st.Node(model.tail[0]);
  const Weights bottom = st.Node(model.tail[1]);
  const Weights edge_mid = 0.5 * (top + bottom);
  const Weights notch = kForkDepth * (st.Center(n) - edge_mid);
  const std::vector<Weights> edge = {top, (2.0 * top + bottom) / 3.0 + notch,
                                     (top + 2.0 * bottom) / 3.0 + notch, bottom};
  for (sim::Side side : {sim::Side::kLeft, sim::Side::kRight}) {
    Net net;
    const std::vector<Weights> root = body_nets[static_cast<int>(side)][2].rows.back();
    for (int j = 0; j < kFinRows; ++j) {
      const double t = static_cast<double>(j) / (kFinRows - 1);
      std::vector<Weights> row;
      for (int k = 0; k < kCols; ++k)
        row.push_back((1.0 - t) * root[static_cast<size_t>(k)] + t * edge[static_cast<size_t>(k)]);
      net.rows.push_back(row);
    }
    layout.patches.push_back(MakePatch(std::string("caudal_") + sim::SideName(side),
                                       PatchKind::kCaudal, net, num_nodes));
  }

  // Points on the body surface at (u, station) of one side, as weights.
  auto surface = [&](sim::Side side, double u, double s) {
    const int sec = s < head_end ? 0 : (s < body_end ? 1 : 2);
    const double s0 = sec == 0 ? 0.0 : (sec == 1 ? head_end : body_end);
    const double s1 = sec == 0 ? head_end : (sec == 1 ? body_end : n);
    return PointWeights(layout.patches[static_cast<size_t>(2 * sec + static_cast<int>(side))], u,
                        (s - s0) / (s1 - s0));
  };
  // A fin along stations [a, b] of the body surface at u on one side; up = the direction it
  // rises in (from the section centre toward the given corner pair), sized by the local ring.
  auto fin = [&](const std::string& name, sim::Side side, double u, double a, double b, int c0,
                 int c1, const double lift[4], const double sweep[4]) {
    std::vector<Weights> root, up, back;
    for (int k = 0; k < kCols; ++k) {
      const double s = a + (b - a) * k / (kCols - 1);
      root.push_back(surface(side, u, s));
      up.push_back(st.Mid(s, c0, c1) - st.Center(s));
      back.push_back(st.Center(std::min<double>(s + 0.5, n)) - st.Center(s));
    }
    layout.patches.push_back(
        MakePatch(name, PatchKind::kFin, FinNet(root, up, back, lift, sweep), num_nodes));
  };
  const double dorsal_lift[4] = {1.25, 1.15, 0.8, 0.2};
  const double dorsal_sweep[4] = {0.9, 0.8, 0.5, 0.2};
  fin("dorsal", sim::Side::kLeft, 0.0, 0.46 * n, 0.70 * n, kTL, kTR, dorsal_lift, dorsal_sweep);
  const double anal_lift[4] = {1.3, 1.3, 0.9, 0.3};
  const double anal_sweep[4] = {0.8, 0.7, 0.5, 0.2};
  fin("anal", sim::Side::kLeft, 1.0, 0.70 * n, 0.86 * n, kBL, kBR, anal_lift, anal_sweep);
  const double pectoral_lift[4] = {0.9, 1.4, 1.3, 0.5};
  const double pectoral_sweep[4] = {0.3, 0.9, 1.0, 0.4};
  fin("pectoral_left", sim::Side::kLeft, 0.62, 0.27 * n, 0.36 * n, kTL, kBL, pectoral_lift,
      pectoral_sweep);
  fin("pectoral_right", sim::Side::kRight, 0.62, 0.27 * n, 0.36 * n, kTR, kBR, pectoral_lift,
      pectoral_sweep);

  // Normal orientation at rest: out of the body (body, caudal: away from the section's axis
  // point, the mean of the top and bottom edges at the same v), right (dorsal, anal), up
  // (pectorals).
  for (PatchLayout& p : layout.patches) {
    BezierPatch net;
    net.rows = p.rows;
    net.cols = p.cols;
    for (Eigen::Index i = 0; i < p.weights.rows(); ++i)
      net.points.push_back(Apply(p.weights.row(i), model.rest_positions));
    const PatchSample c = Evaluate(net, 0.5, 0.5);
    Vec3 want;
    if (p.kind == PatchKind::kFin)
      want = p.name.rfind("pectoral", 0) == 0 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
    else
      want = c.p - 0.5 * (Evaluate(net, 0.0, 0.5).p + Evaluate(net, 1.0, 0.5).p);
    p.normal_sign = c.pu.cross(c.pv).dot(want) >= 0 ? 1.0 : -1.0;
  }
  return layout;
}

}  // namespace fish::render
