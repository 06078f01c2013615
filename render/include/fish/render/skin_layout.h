#pragma once
/// \file
/// The fish's display skin (docs/model.md section h): twelve Bezier patches whose control points
/// are fixed affine combinations of the simulated nodes, so the skin bends with the body.
///
/// Tu's method (section h) attaches the control points to "patch-nodes", points at fixed
/// bilinear coordinates on the faces of the dynamic model, recomputed from the nodes every
/// frame. fishsim does the same, generalised: every control point is a weighted sum of node
/// positions with weights summing to 1, computed once from the topology (a sparse matrix W,
/// control points = W x nodes). A least-squares fit would cost a solve per frame and let the skin
/// drift from the faces; the fixed weights are exact, cheap and move the skin rigidly with a
/// rigid body motion. The weights come from the faces' bilinear parametrisation:
///  - Body: head (nose to ring 2 of 5), body (ring 2 to 4) and tail (ring 4 to 5), each a left and
///    a right patch of 4 (u, around) x 7 (v, along) control points. Along v, rows sit at equal
///    steps of the ring index, on the faces' straight edges; across u, a half cross-section runs
///    from the top midline (midpoint of the ring's top edge) to the bottom midline, with its two
///    inner control points at 4/3 of the way to the ring's corners, so the section is close to
///    the ellipse through the four face midlines (a cubic's widest point is 3/4 of its control
///    polygon's). Where two body patches meet, the shared control row is put on the chord between
///    its neighbours, so the skin is tangent-continuous across the join.
///  - Caudal fin: a left and a right 4 x 4 patch from ring 5's cross-section to the tail edge
///    (the dynamic model's tail segment), with a forked trailing edge.
///  - Dorsal, anal and the two pectoral fins: thin 4 x 4 sheets rooted on the body surface (their
///    root rows are points of the body patches), sized in proportion to the local ring.
/// The rings must number at least 3; the split scales with their number (head to 0.4 n, body to
/// 0.8 n rounded, tail to n).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fish/render/bezier.h"
#include "fish/sim/model.h"
#include "fish/sim/result.h"

namespace fish::render {

/// What a patch is, for drawing and for the fins on/off switch.
enum class PatchKind {
  kBody,    ///< Head, body and tail halves: the closed skin.
  kCaudal,  ///< The caudal fin's two sides (part of the dynamic model, always drawn).
  kFin,     ///< Dorsal, anal and pectoral fins: thin sheets, hidden by "no fins".
};

/// One patch: its control net as weights over the nodes.
struct PatchLayout {
  std::string name;  ///< e.g. "head_left", "dorsal".
  PatchKind kind = PatchKind::kBody;
  int rows = 0;  ///< Control points along v.
  int cols = 0;  ///< Control points along u.
  /// (rows * cols) x num_nodes: control point j * cols + k = row of W times the node positions.
  /// Each row sums to 1.
  Eigen::MatrixXd weights;
  /// +1 or -1: multiplies dP/du x dP/dv so that the normal points out of the body (body and
  /// caudal patches), to the fish's right (dorsal, anal) or up (pectorals) at rest.
  double normal_sign = 1.0;
};

/// The twelve patches, in the order: head, body, tail (left, right each), caudal left and
/// right, dorsal, anal, pectoral left and right.
struct SkinLayout {
  int num_nodes = 0;                 ///< Nodes of the fish the weights refer to.
  std::vector<PatchLayout> patches;  ///< The patches.
};

/// Builds the skin of a model (at least 3 rings, each of 4 nodes, a nose and two tail tips).
sim::Result<SkinLayout> BuildSkinLayout(const sim::FishModel& model);

/// The control net of one patch for node positions (one row per node), length units.
BezierPatch ControlNet(const PatchLayout& patch, const sim::NodeMatrix& nodes);

}  // namespace fish::render
