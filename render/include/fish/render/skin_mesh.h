#pragma once
/// \file
/// Tessellation of the skin (docs/model.md section h): every patch evaluated in Bernstein form on a
/// grid of (steps_u + 1) x (steps_v + 1) vertices (default 20 x 20 steps, Tu's 0.05), with
/// normals from dP/du x dP/dv and texture coordinates. The Bernstein values are tabulated once;
/// Update recomputes the control points from the nodes and re-evaluates the surfaces.

#include <cstdint>
#include <vector>

#include "fish/render/skin_layout.h"

namespace fish::render {

/// Vertices and triangles of the tessellated skin, ready for a GL vertex buffer.
struct SkinMesh {
  /// Where one patch's vertices and triangle indices sit in the arrays below.
  struct Range {
    int first_vertex = 0;               ///< Index of the patch's first vertex.
    int num_vertices = 0;               ///< (steps_u + 1) * (steps_v + 1).
    int first_index = 0;                ///< Offset of its first triangle index.
    int num_indices = 0;                ///< 6 * steps_u * steps_v.
    PatchKind kind = PatchKind::kBody;  ///< Copied from the layout.
  };
  std::vector<float> positions;        ///< x, y, z per vertex, length units.
  std::vector<float> normals;          ///< Unit normal per vertex (see PatchLayout::normal_sign).
  std::vector<float> uvs;              ///< Texture coordinates s, t in [0, 1] per vertex.
  std::vector<std::uint32_t> indices;  ///< Triangles, counter-clockwise seen from the normal side.
  std::vector<Range> ranges;           ///< One per patch, in layout order.
  int steps_u = 0;                     ///< Grid steps along u the triangles are for (0: none).
  int steps_v = 0;                     ///< Grid steps along v the triangles are for (0: none).

  /// Number of vertices.
  int num_vertices() const { return static_cast<int>(positions.size() / 3); }
};

/// Evaluates a SkinLayout for node positions. Texture coordinates are the side view of the rest
/// pose: s runs from the nose (0) to the tail tip (1) along -x, t from the highest point (0,
/// top of the image) to the lowest (1), over the whole skin with fins; so a photograph of a fish
/// seen from its side, nose to the left, maps onto it as it is.
class SkinTessellator {
 public:
  /// steps_u, steps_v >= 1: grid steps per patch. rest_nodes: the model's rest positions.
  SkinTessellator(SkinLayout layout, const sim::NodeMatrix& rest_nodes, int steps_u = 20,
                  int steps_v = 20);

  /// Re-evaluates every patch for these node positions (one row per node) into mesh: positions
  /// and normals change; uvs are this tessellator's; indices and ranges are made when mesh is
  /// new or was last filled at another tessellation, and kept otherwise.
  void Update(const sim::NodeMatrix& nodes, SkinMesh* mesh) const;

  /// The control nets for these node positions, one per patch (for drawing the nets).
  std::vector<BezierPatch> ControlNets(const sim::NodeMatrix& nodes) const;

  /// The layout evaluated.
  const SkinLayout& layout() const { return layout_; }
  /// Grid steps per patch along u.
  int steps_u() const { return steps_u_; }
  /// Grid steps per patch along v.
  int steps_v() const { return steps_v_; }

 private:
  struct Table {  // Bernstein values and derivatives of one degree at the grid parameters
    int degree = 0;
    std::vector<double> b, db;  // (steps + 1) x (degree + 1)
  };
  const Table& TableFor(int degree, bool along_u) const;
  void Evaluate(const sim::NodeMatrix& nodes, SkinMesh* mesh) const;

  SkinLayout layout_;
  int steps_u_, steps_v_;
  std::vector<Table> tables_u_, tables_v_;
  std::vector<float> uvs_;
};

}  // namespace fish::render
