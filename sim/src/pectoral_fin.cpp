#include "fish/sim/pectoral_fin.h"

#include <cmath>

#include "fish/sim/result.h"

namespace fish::sim {
namespace {

Vec3 Node(const NodeMatrix& m, int i) { return m.row(i).transpose(); }

}  // namespace

FinGeometry ComputeFinGeometry(const FishModel& model, const NodeMatrix& positions) {
  FISH_ASSERT(model.rings.size() >= 2);
  FinGeometry g;
  // Ring order: top-right, top-left, bottom-left, bottom-right.
  Vec3 lateral = Vec3::Zero(), up = Vec3::Zero();
  for (int r = 0; r < 2; ++r) {
    const RingDef& ring = model.rings[r];
    lateral += Node(positions, ring[0]) + Node(positions, ring[3]) - Node(positions, ring[1]) -
               Node(positions, ring[2]);
    up += Node(positions, ring[0]) + Node(positions, ring[1]) - Node(positions, ring[2]) -
          Node(positions, ring[3]);
  }
  g.lateral = lateral.normalized();
  g.up = (up - up.dot(g.lateral) * g.lateral).normalized();
  g.forward = g.up.cross(g.lateral);
  const RingDef& first = model.rings[0];
  g.left_nodes[0] = first[1];
  g.left_nodes[1] = first[2];
  g.right_nodes[0] = first[0];
  g.right_nodes[1] = first[3];
  return g;
}

Vec3 FinNormal(const FinGeometry& g, double phi) {
  return std::cos(phi) * g.up - std::sin(phi) * g.forward;
}

void ComputeFinForces(const FishModel& model, const NodeMatrix& positions,
                      const NodeMatrix& velocities, const Vec3& current,
                      const PectoralFinParams& params, const FinCommand& command,
                      NodeMatrix& fin_force) {
  fin_force.setZero();
  const FinGeometry g = ComputeFinGeometry(model, positions);
  const double area = params.area_bl2 * model.body_length * model.body_length;
  // One fin: the root's relative velocity, the plate force, half to each root node.
  auto apply = [&](const int(&nodes)[2], double phi) {
    const Vec3 v = 0.5 * (Node(velocities, nodes[0]) + Node(velocities, nodes[1])) - current;
    const Vec3 half = 0.5 * FinForce(FinNormal(g, phi), v, params.coefficient, area);
    fin_force.row(nodes[0]) += half.transpose();
    fin_force.row(nodes[1]) += half.transpose();
  };
  apply(g.left_nodes, command.left);
  apply(g.right_nodes, command.right);
}

}  // namespace fish::sim
