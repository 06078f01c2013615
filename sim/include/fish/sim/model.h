#pragma once
/// \file
/// FishModel: the immutable, validated, derived form of a FishDef (docs/architecture.md section 2,
/// level 2). Built once by BuildModel, passed as const FishModel&, shareable by many fish.

#include <array>
#include <vector>

#include "fish/sim/fish_def.h"
#include "fish/sim/result.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// One unit, resolved: node indices, class, constants and natural rest length.
struct Unit {
  int i = 0;                                 ///< First node.
  int j = 0;                                 ///< Second node.
  UnitClass unit_class = UnitClass::kOther;  ///< Class.
  double stiffness = 0.0;                    ///< Elasticity c, force / length unit.
  double damping = 0.0;                      ///< Viscosity gamma, force / (length unit / s).
  double rest_length = 0.0;                  ///< Natural rest length l, length units (> 0).
};

/// One muscle, resolved.
struct Muscle {
  int unit = 0;                    ///< Unit index.
  int segment = 0;                 ///< 0 front, 1 middle, 2 back.
  Side side = Side::kLeft;         ///< Body side.
  double relaxed_length = 0.0;     ///< Rest length at activation 0 (natural), length units.
  double contracted_length = 0.0;  ///< Rest length at activation 1, length units.
  /// Rest length at activation 1 with the fast fibres recruited (MuscleCommand::fast_fibres),
  /// length units; equals contracted_length unless the fish sets fast_contracted_ratio.
  double fast_contracted_length = 0.0;
};

/// One outer face, resolved. Triangles store their first corner again as the fourth, so the
/// area vector 1/2 (P2 - P0) x (P3 - P1) is exact for both shapes (docs/model.md section e).
struct Face {
  std::array<int, 4> corners{};  ///< Corner nodes; corners[3] == corners[0] for a triangle.
  int num_corners = 4;           ///< Distinct corners: 3 or 4.
};

/// A station of the backbone used by the reactive water model (docs/model.md section o).
struct BackboneStation {
  std::vector<int> nodes;  ///< Nodes whose mean position is the station (1, 2 or 4).
  double span = 0.0;       ///< Dorsal-ventral span d at rest, length units (0 at the nose).
  int ring = -1;           ///< Ring index, or -1 for the tail edge and the nose.
  /// Taylor's resistive force (resistive_force.h), at rest: the section's height seen by a
  /// sideways flow (= span), length units.
  double depth = 0.0;
  /// Its width seen by an up-down flow (0 at the tail fin's edge, a plate), length units.
  double width = 0.0;
  /// Its wetted perimeter (a ring's four edges; both sides of the tail fin, 2 span), length units.
  double perimeter = 0.0;
  /// Rings only: the signed heights at rest of the neighbouring stations' centroids above the
  /// ring's plane, along the unit RingPlaneNormal (ahead: the next station toward the nose; behind:
  /// the previous one, toward the tail), length units; 0 for the tail edge and the nose. A body
  /// whose neighbour has crossed to the other side of a ring's plane (height of the opposite
  /// sign) has turned inside out there (step.h, FailureKind::kInverted).
  double rest_height_ahead = 0.0;
  double rest_height_behind = 0.0;  ///< See rest_height_ahead.
};

/// Normal of a ring's plane, not normalised: the cross product of its diagonals
/// (node 0 - node 2) x (node 1 - node 3), RingDef order (top-right, top-left, bottom-left,
/// bottom-right), length units^2. Its sign is fixed by the ring's node order, not by the shape.
inline Vec3 RingPlaneNormal(const NodeMatrix& x, const RingDef& ring) {
  const Vec3 d02 = (x.row(ring[0]) - x.row(ring[2])).transpose();
  const Vec3 d13 = (x.row(ring[1]) - x.row(ring[3])).transpose();
  return d02.cross(d13);
}

/// Mean position of a station's nodes, length units.
inline Vec3 StationCentroid(const NodeMatrix& x, const BackboneStation& station) {
  Vec3 sum = Vec3::Zero();
  for (int k : station.nodes) sum += x.row(k).transpose();
  return DivideByCount(sum, static_cast<int>(station.nodes.size()));
}

/// One rank-1 term of Lighthill's added mass (docs/model.md section o; added_mass.h): the water's
/// kinetic energy (1/2) factor M_K (n_K . sum_k c_k v_k)^2, with M_K and n_K the lumped added mass
/// and lateral normal of station K at the step's time, and c_k the weights of the term's nodes.
struct AddedMassTerm {
  int station = 0;              ///< Index into FishModel::stations.
  double factor = 1.0;          ///< Multiplies M_K: 1 for the section's sideways motion.
  std::vector<int> nodes;       ///< The nodes whose velocities the term reads.
  std::vector<double> weights;  ///< Their weights c_k (dimensionless).
};

/// Where one unit's entries live in the band storage of the 23 x 23 system matrix.
struct UnitBandSlots {
  int ii = 0;  ///< Offset of the (i,i) diagonal entry.
  int jj = 0;  ///< Offset of the (j,j) diagonal entry.
  int ij = 0;  ///< Offset of the off-diagonal entry (max(i,j), min(i,j)).
};

/// The immutable model.
struct FishModel {
  std::vector<Vec3> rest_positions;  ///< Rest positions (after body_length scaling), length units.
  std::vector<double> masses;        ///< Node masses, mass units.
  std::vector<double> inverse_masses;  ///< 1 / mass.
  std::vector<Unit> units;             ///< All units.
  std::vector<Muscle> muscles;         ///< All muscle units.
  std::vector<Face> faces;             ///< Outer faces.
  std::vector<RingDef> rings;          ///< Cross-section rings, head to tail.
  int nose = 0;                        ///< Nose node.
  std::array<int, 2> tail{0, 0};       ///< Tail-fin tips (top, bottom).
  double total_mass = 0.0;             ///< Sum of node masses, mass units.
  double body_length = 0.0;            ///< Nose-to-tail extent along x at rest, length units.
  double skin_volume = 0.0;            ///< Volume enclosed by the faces at rest, length units^3.
  double skin_area = 0.0;  ///< Wetted area: the faces' total area at rest, length units^2.
  /// Backbone stations: the tail edge first, then the rings from the last to the first, the nose.
  std::vector<BackboneStation> stations;
  /// Lighthill's added mass as rank-1 terms (added_mass.h): each station's sideways motion, then
  /// the roll of each station with a top and a bottom (the rings and the tail edge).
  std::vector<AddedMassTerm> added_mass_terms;
  int half_bandwidth = 0;  ///< max |i - j| over units and added-mass term node pairs.
  std::vector<UnitBandSlots> band_slots;  ///< Per unit, its slots in the band system matrix.
  /// Skyline profile of the system matrix: per node i, the smallest j <= i that shares a unit or
  /// an added-mass term with i (or i itself). Row widths 4-7 for the default fish against the
  /// band's 7.
  std::vector<int> profile_first_column;

  /// Number of nodes.
  int num_nodes() const { return static_cast<int>(masses.size()); }
  /// Number of units.
  int num_units() const { return static_cast<int>(units.size()); }
  /// Count of units of one class.
  int CountUnits(UnitClass c) const;
  /// Count of muscles in one segment on one side.
  int CountMuscles(int segment, Side side) const;
};

/// Validates a definition and derives the model. Errors name the offending element, e.g.
/// "node 3: mass must be > 0 (got -1)". Checks: at least 4 nodes; masses > 0 and finite;
/// positions finite; unit ends in range and distinct; no duplicate units; rest lengths > 0;
/// constants finite and >= 0; every muscle unit listed once as a muscle and every muscle's unit of
/// class muscle; each of the 3 segments x 2 sides has a muscle; faces with 3-4 distinct corners in
/// range, non-degenerate, and closing the skin consistently with outward normals (every edge in
/// two faces running opposite ways, positive enclosed volume); rings, nose and tail in
/// range; contracted_ratio in (0, 1]; fast_contracted_ratio in (0, contracted_ratio]; body_length >
/// 0 when set.
Result<FishModel> BuildModel(const FishDef& def);

}  // namespace fish::sim
