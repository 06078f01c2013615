#include "fish/sim/model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "fish/sim/face_geometry.h"

namespace fish::sim {
namespace {

// Builds "what: message" errors with stream syntax.
template <typename... Args>
Error Fail(Args&&... args) {
  std::ostringstream os;
  (os << ... << std::forward<Args>(args));
  return Error{os.str()};
}

bool Finite3(const std::array<double, 3>& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// The faces must form the body's closed skin with outward normals: every edge is shared by
// exactly two faces that run along it in opposite directions (a consistently oriented closed
// surface), and the enclosed signed volume (divergence theorem) is positive. A per-face test
// against the body centroid is not enough: the tail's top and bottom triangles face mostly
// forward, away from the centroid's side.
std::optional<Error> CheckClosedOutwardSkin(const std::vector<Face>& faces, const NodeMatrix& x,
                                            double& volume) {
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edges;  // -> (face, direction)
  for (size_t f = 0; f < faces.size(); ++f) {
    const Face& face = faces[f];
    for (int a = 0; a < face.num_corners; ++a) {
      const int p = face.corners[a], q = face.corners[(a + 1) % face.num_corners];
      edges[{std::min(p, q), std::max(p, q)}].push_back({static_cast<int>(f), p < q ? 1 : -1});
    }
  }
  for (const auto& [edge, uses] : edges) {
    if (uses.size() != 2)
      return Fail("face ", uses[0].first, ": edge ", edge.first, "-", edge.second, " belongs to ",
                  uses.size(), " faces, not 2; the faces must close the body's skin");
    if (uses[0].second == uses[1].second)
      return Fail("face ", uses[1].first, ": edge ", edge.first, "-", edge.second,
                  " runs the same way as in face ", uses[0].first,
                  "; list every face's corners counter-clockwise as seen from outside");
  }
  // Volume = 1/3 sum over faces of (face centroid . area vector).
  volume = 0;
  for (const Face& face : faces) volume += FaceMean(x, face).dot(FaceAreaVector(x, face)) / 3.0;
  if (!(volume > 0))
    return Fail("faces: the skin encloses a volume of ", volume,
                " (normals point inward); list the corners counter-clockwise as seen from outside");
  return std::nullopt;
}

}  // namespace

const char* UnitClassName(UnitClass c) {
  switch (c) {
    case UnitClass::kCross:
      return "cross";
    case UnitClass::kMuscle:
      return "muscle";
    case UnitClass::kOther:
      return "other";
  }
  return "?";
}

const char* SideName(Side s) { return s == Side::kLeft ? "left" : "right"; }

const char* SegmentName(int segment) {
  static const char* const kNames[kNumMuscleSegments] = {"front", "middle", "back"};
  return segment >= 0 && segment < kNumMuscleSegments ? kNames[segment] : "?";
}

int FishModel::CountUnits(UnitClass c) const {
  return static_cast<int>(
      std::count_if(units.begin(), units.end(), [c](const Unit& u) { return u.unit_class == c; }));
}

int FishModel::CountMuscles(int segment, Side side) const {
  return static_cast<int>(std::count_if(muscles.begin(), muscles.end(), [&](const Muscle& m) {
    return m.segment == segment && m.side == side;
  }));
}

Result<FishModel> BuildModel(const FishDef& def) {
  FishModel model;
  const int n = static_cast<int>(def.nodes.size());
  if (n < 4) return Fail("fish: needs at least 4 nodes (got ", n, ")");
  auto node_ok = [n](int k) { return k >= 0 && k < n; };

  // Nodes: finite positions, positive finite masses.
  for (int k = 0; k < n; ++k) {
    const NodeDef& nd = def.nodes[k];
    if (!Finite3(nd.position)) return Fail("node ", k, ": position must be finite");
    if (!std::isfinite(nd.mass) || nd.mass <= 0)
      return Fail("node ", k, ": mass must be > 0 (got ", nd.mass, ")");
  }
  if (!node_ok(def.nose)) return Fail("nose: node ", def.nose, " is out of range [0, ", n, ")");
  for (int t : def.tail)
    if (!node_ok(t)) return Fail("tail: node ", t, " is out of range [0, ", n, ")");
  if (def.rings.size() < 2)
    return Fail("rings: need at least 2 rings (got ", def.rings.size(), ")");
  for (size_t r = 0; r < def.rings.size(); ++r)
    for (int k : def.rings[r])
      if (!node_ok(k)) return Fail("ring ", r, ": node ", k, " is out of range [0, ", n, ")");
  if (!(def.contracted_ratio > 0 && def.contracted_ratio <= 1))
    return Fail("contracted_ratio must be in (0, 1] (got ", def.contracted_ratio, ")");
  const double fast_ratio = def.fast_contracted_ratio.value_or(def.contracted_ratio);
  if (!(fast_ratio > 0 && fast_ratio <= def.contracted_ratio))
    return Fail("fast_contracted_ratio must be in (0, contracted_ratio = ", def.contracted_ratio,
                "] (got ", fast_ratio, ")");

  // Positions, scaled about the nose so that the x extent equals body_length when requested.
  double min_x = def.nodes[0].position[0], max_x = min_x;
  for (const NodeDef& nd : def.nodes) {
    min_x = std::min(min_x, nd.position[0]);
    max_x = std::max(max_x, nd.position[0]);
  }
  if (!(max_x > min_x)) return Fail("fish: nodes have no extent along x (the body axis)");
  double scale = 1.0;
  if (def.body_length) {
    if (!std::isfinite(*def.body_length) || *def.body_length <= 0)
      return Fail("body_length must be > 0 (got ", *def.body_length, ")");
    scale = *def.body_length / (max_x - min_x);
  }
  const std::array<double, 3>& nose = def.nodes[def.nose].position;
  for (const NodeDef& nd : def.nodes) {
    Vec3 p;
    for (int q = 0; q < 3; ++q)
      p[q] = scale == 1.0 ? nd.position[q] : nose[q] + scale * (nd.position[q] - nose[q]);
    model.rest_positions.push_back(p);
    model.masses.push_back(nd.mass);
    model.inverse_masses.push_back(1.0 / nd.mass);
    model.total_mass += nd.mass;
  }
  model.body_length = scale * (max_x - min_x);

  if (!(std::isfinite(def.time_scale) && def.time_scale > 0))
    return Fail("time_scale must be > 0 (got ", def.time_scale, ")");
  const double stiffness_factor = def.time_scale * def.time_scale;
  const double damping_factor = def.time_scale;

  // Class constants.
  for (int c = 0; c < kNumUnitClasses; ++c) {
    const ClassConstants& k = def.class_constants[c];
    const char* name = UnitClassName(static_cast<UnitClass>(c));
    if (!std::isfinite(k.stiffness) || k.stiffness < 0)
      return Fail("class ", name, ": stiffness must be finite and >= 0 (got ", k.stiffness, ")");
    if (!std::isfinite(k.damping) || k.damping < 0)
      return Fail("class ", name, ": damping must be finite and >= 0 (got ", k.damping, ")");
  }

  // Units: ends in range and distinct, no duplicates, positive rest length, valid constants.
  std::set<std::pair<int, int>> seen;
  for (size_t u = 0; u < def.units.size(); ++u) {
    const UnitDef& ud = def.units[u];
    if (!node_ok(ud.i) || !node_ok(ud.j))
      return Fail("unit ", u, ": node index out of range [0, ", n, ") in (", ud.i, ", ", ud.j, ")");
    if (ud.i == ud.j) return Fail("unit ", u, ": both ends are node ", ud.i);
    if (!seen.insert({std::min(ud.i, ud.j), std::max(ud.i, ud.j)}).second)
      return Fail("unit ", u, ": duplicates another unit between nodes ", ud.i, " and ", ud.j);
    const ClassConstants& k = def.class_constants[static_cast<int>(ud.unit_class)];
    Unit unit;
    unit.i = ud.i;
    unit.j = ud.j;
    unit.unit_class = ud.unit_class;
    unit.stiffness = ud.stiffness.value_or(k.stiffness) * stiffness_factor;
    unit.damping = ud.damping.value_or(k.damping) * damping_factor;
    if (!std::isfinite(unit.stiffness) || unit.stiffness < 0)
      return Fail("unit ", u, ": stiffness must be finite and >= 0 (got ", unit.stiffness, ")");
    if (!std::isfinite(unit.damping) || unit.damping < 0)
      return Fail("unit ", u, ": damping must be finite and >= 0 (got ", unit.damping, ")");
    // Rest length: computed exactly as the step computes current lengths, so a body at rest has
    // zero elongation bit for bit.
    const Vec3 r = model.rest_positions[ud.j] - model.rest_positions[ud.i];
    unit.rest_length = std::sqrt(r.squaredNorm());
    if (!(unit.rest_length > 0))
      return Fail("unit ", u, ": rest length is 0 (nodes ", ud.i, " and ", ud.j,
                  " are at the same place)");
    model.units.push_back(unit);
  }
  if (model.units.empty()) return Fail("fish: has no units");

  // Muscles: each muscle-class unit exactly once; segment and side valid; all 6 groups present.
  std::vector<int> muscle_of(model.units.size(), -1);
  for (size_t m = 0; m < def.muscles.size(); ++m) {
    const MuscleDef& md = def.muscles[m];
    if (md.unit < 0 || md.unit >= model.num_units())
      return Fail("muscle ", m, ": unit ", md.unit, " is out of range [0, ", model.num_units(),
                  ")");
    const Unit& u = model.units[md.unit];
    if (u.unit_class != UnitClass::kMuscle)
      return Fail("muscle ", m, ": unit ", md.unit, " has class ", UnitClassName(u.unit_class),
                  ", not muscle");
    if (md.segment < 0 || md.segment >= kNumMuscleSegments)
      return Fail("muscle ", m, ": segment must be 0, 1 or 2 (got ", md.segment, ")");
    if (muscle_of[md.unit] >= 0)
      return Fail("muscle ", m, ": unit ", md.unit, " is already muscle ", muscle_of[md.unit]);
    muscle_of[md.unit] = static_cast<int>(m);
    model.muscles.push_back({md.unit, md.segment, md.side, u.rest_length,
                             def.contracted_ratio * u.rest_length, fast_ratio * u.rest_length});
  }
  for (int u = 0; u < model.num_units(); ++u)
    if (model.units[u].unit_class == UnitClass::kMuscle && muscle_of[u] < 0)
      return Fail("unit ", u, ": has class muscle but is not listed under muscles");
  for (int s = 0; s < kNumMuscleSegments; ++s)
    for (Side side : {Side::kLeft, Side::kRight})
      if (model.CountMuscles(s, side) == 0)
        return Fail("muscles: the ", SegmentName(s), " segment has no ", SideName(side), " muscle");

  // Faces: 3-4 distinct corners in range, non-degenerate.
  NodeMatrix rest(n, 3);
  for (int k = 0; k < n; ++k) rest.row(k) = model.rest_positions[k].transpose();
  for (size_t f = 0; f < def.faces.size(); ++f) {
    const std::vector<int>& c = def.faces[f].corners;
    if (c.size() != 3 && c.size() != 4)
      return Fail("face ", f, ": needs 3 or 4 corners (got ", c.size(), ")");
    for (size_t a = 0; a < c.size(); ++a) {
      if (!node_ok(c[a]))
        return Fail("face ", f, ": corner ", c[a], " is out of range [0, ", n, ")");
      for (size_t b = 0; b < a; ++b)
        if (c[a] == c[b]) return Fail("face ", f, ": corner ", c[a], " appears twice");
    }
    Face face;
    face.num_corners = static_cast<int>(c.size());
    for (int a = 0; a < 4; ++a) face.corners[a] = c[a < face.num_corners ? a : 0];
    if (!(FaceAreaVector(rest, face).norm() > 0))
      return Fail("face ", f, ": has zero area at rest");
    model.faces.push_back(face);
  }
  if (auto err = CheckClosedOutwardSkin(model.faces, rest, model.skin_volume)) return *err;
  for (const Face& face : model.faces) model.skin_area += FaceAreaVector(rest, face).norm();

  // Backbone stations for the reactive water model (docs/model.md section o), tail to nose: the
  // tail edge, the rings from the last to the first, the nose; each with its rest span d.
  {
    const std::vector<Vec3>& p = model.rest_positions;
    BackboneStation tail;
    tail.nodes = {def.tail[0], def.tail[1]};
    tail.span = (model.rest_positions[def.tail[0]] - model.rest_positions[def.tail[1]]).norm();
    tail.depth = tail.span;
    tail.perimeter = 2.0 * tail.span;  // a thin plate, wetted on both sides
    model.stations.push_back(tail);
    for (size_t r = def.rings.size(); r-- > 0;) {
      const RingDef& ring = def.rings[r];
      BackboneStation st;
      st.nodes = {ring[0], ring[1], ring[2], ring[3]};
      // Top pair to bottom pair.
      st.span = 0.5 * (p[ring[0]] + p[ring[1]] - p[ring[2]] - p[ring[3]]).norm();
      st.ring = static_cast<int>(r);
      // Right pair to left pair; the perimeter round the ring's four edges.
      st.depth = st.span;
      st.width = 0.5 * (p[ring[0]] + p[ring[3]] - p[ring[1]] - p[ring[2]]).norm();
      for (int a = 0; a < 4; ++a) st.perimeter += (p[ring[(a + 1) % 4]] - p[ring[a]]).norm();
      model.stations.push_back(st);
    }
    BackboneStation tip;
    tip.nodes = {def.nose};
    tip.span = 0.0;
    model.stations.push_back(tip);
    // Each ring's neighbours' heights above its plane at rest (the inside-out check's signs).
    NodeMatrix x(model.num_nodes(), 3);
    for (int i = 0; i < model.num_nodes(); ++i) x.row(i) = p[i].transpose();
    for (size_t j = 1; j + 1 < model.stations.size(); ++j) {
      BackboneStation& st = model.stations[j];
      const Vec3 c = StationCentroid(x, st);
      const Vec3 normal = RingPlaneNormal(x, def.rings[st.ring]).normalized();
      st.rest_height_ahead = (StationCentroid(x, model.stations[j + 1]) - c).dot(normal);
      st.rest_height_behind = (StationCentroid(x, model.stations[j - 1]) - c).dot(normal);
      if (st.rest_height_ahead == 0 || st.rest_height_behind == 0)
        return Fail("ring ", st.ring, ": a neighbouring station lies in the ring's plane at rest");
    }
  }
  // Lighthill's added mass, one rank-1 term per motion of a cross-section (added_mass.h). The
  // sideways motion of station K is the mean of its nodes' velocities along n_K: weights 1/N_K,
  // the station's whole lumped added mass M_K. A section that is a flat plate of span d = 2a
  // rolling at rate omega about the backbone carries the water's added moment of inertia
  // (pi/8) rho a^4 = m a^2 / 8 per length (m = pi rho a^2; Newman 1977, Marine Hydrodynamics,
  // section 4.13), and omega = (v_top - v_bottom) . n / d: kinetic energy (1/2)(M_K / 32)
  // ((v_top - v_bottom) . n)^2, the top and bottom the means of their nodes (the rings' first
  // and last two, the tail edge's two).
  // Terms in the order of their first node (the nose's first, the tail edge's last), so that a
  // forward substitution of their columns can skip the rows above each (WoodburyScratch).
  for (size_t k = model.stations.size(); k-- > 0;) {
    const BackboneStation& st = model.stations[k];
    AddedMassTerm sideways;
    sideways.station = static_cast<int>(k);
    sideways.nodes = st.nodes;
    sideways.weights.assign(st.nodes.size(), 1.0 / static_cast<double>(st.nodes.size()));
    model.added_mass_terms.push_back(sideways);
    if (st.nodes.size() < 2) continue;  // the nose: a point, no roll
    AddedMassTerm roll;
    roll.station = static_cast<int>(k);
    roll.factor = 1.0 / 32.0;
    roll.nodes = st.nodes;
    const double half = 1.0 / static_cast<double>(st.nodes.size() / 2);
    for (size_t a = 0; a < st.nodes.size(); ++a)
      roll.weights.push_back(a < st.nodes.size() / 2 ? half : -half);
    model.added_mass_terms.push_back(roll);
  }

  // Band pattern of the system matrix, built once: half-bandwidth and each unit's slots.
  // Storage is the lower band, row-major, (half_bandwidth + 1) entries per row, diagonal last.
  // The added mass couples the nodes of each of its terms (added_mass.h): their pairs are in
  // the pattern too (in the section m fish every such pair is already a unit).
  std::vector<std::pair<int, int>> pairs;
  for (const Unit& u : model.units) pairs.emplace_back(u.i, u.j);
  for (const AddedMassTerm& term : model.added_mass_terms)
    for (int a : term.nodes)
      for (int b : term.nodes)
        if (a < b) pairs.emplace_back(a, b);
  for (const auto& [i, j] : pairs)
    model.half_bandwidth = std::max(model.half_bandwidth, std::abs(i - j));
  const int w = model.half_bandwidth;
  auto slot = [w](int row, int col) { return row * (w + 1) + (col - row + w); };
  for (const Unit& u : model.units) {
    // Ring-closing units have i > j: always address the lower triangle (row = max, col = min).
    const int hi = std::max(u.i, u.j), lo = std::min(u.i, u.j);
    model.band_slots.push_back({slot(u.i, u.i), slot(u.j, u.j), slot(hi, lo)});
  }

  model.profile_first_column.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) model.profile_first_column[i] = i;
  for (const auto& [i, j] : pairs) {
    const int hi = std::max(i, j), lo = std::min(i, j);
    model.profile_first_column[hi] = std::min(model.profile_first_column[hi], lo);
  }

  model.rings = def.rings;
  model.nose = def.nose;
  model.tail = def.tail;
  return model;
}

}  // namespace fish::sim
