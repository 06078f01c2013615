#include "fish/render/skin_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fish::render {
namespace {

void BuildTables(int degree, int steps, std::vector<double>* b, std::vector<double>* db) {
  const int n = degree + 1;
  b->assign(static_cast<size_t>((steps + 1) * n), 0.0);
  db->assign(b->size(), 0.0);
  for (int i = 0; i <= steps; ++i)
    BernsteinAll(degree, static_cast<double>(i) / steps, b->data() + i * n, db->data() + i * n);
}

}  // namespace

SkinTessellator::SkinTessellator(SkinLayout layout, const sim::NodeMatrix& rest_nodes, int steps_u,
                                 int steps_v)
    : layout_(std::move(layout)), steps_u_(std::max(1, steps_u)), steps_v_(std::max(1, steps_v)) {
  for (const PatchLayout& p : layout_.patches) {
    for (auto [degree, steps, tables] : {std::tuple{p.cols - 1, steps_u_, &tables_u_},
                                         std::tuple{p.rows - 1, steps_v_, &tables_v_}}) {
      if (std::none_of(tables->begin(), tables->end(),
                       [d = degree](const Table& t) { return t.degree == d; })) {
        Table t;
        t.degree = degree;
        BuildTables(degree, steps, &t.b, &t.db);
        tables->push_back(std::move(t));
      }
    }
  }
  // Texture coordinates: side view (x, y) of the rest skin, scaled to [0, 1].
  SkinMesh rest;
  Evaluate(rest_nodes, &rest);
  float x_min = std::numeric_limits<float>::max(), x_max = -x_min, y_min = x_min, y_max = -x_min;
  for (size_t v = 0; v < rest.positions.size(); v += 3) {
    x_min = std::min(x_min, rest.positions[v]);
    x_max = std::max(x_max, rest.positions[v]);
    y_min = std::min(y_min, rest.positions[v + 1]);
    y_max = std::max(y_max, rest.positions[v + 1]);
  }
  uvs_.resize(rest.positions.size() / 3 * 2);
  for (size_t v = 0; v < rest.positions.size() / 3; ++v) {
    uvs_[2 * v] = (x_max - rest.positions[3 * v]) / (x_max - x_min);
    uvs_[2 * v + 1] = (y_max - rest.positions[3 * v + 1]) / (y_max - y_min);
  }
}

const SkinTessellator::Table& SkinTessellator::TableFor(int degree, bool along_u) const {
  const std::vector<Table>& tables = along_u ? tables_u_ : tables_v_;
  for (const Table& t : tables)
    if (t.degree == degree) return t;
  return tables.front();  // unreachable: every degree of the layout is tabulated
}

std::vector<BezierPatch> SkinTessellator::ControlNets(const sim::NodeMatrix& nodes) const {
  std::vector<BezierPatch> nets;
  nets.reserve(layout_.patches.size());
  for (const PatchLayout& p : layout_.patches) nets.push_back(ControlNet(p, nodes));
  return nets;
}

void SkinTessellator::Update(const sim::NodeMatrix& nodes, SkinMesh* mesh) const {
  Evaluate(nodes, mesh);
  mesh->uvs = uvs_;
}

void SkinTessellator::Evaluate(const sim::NodeMatrix& nodes, SkinMesh* mesh) const {
  const int nu = steps_u_ + 1, nv = steps_v_ + 1;
  const size_t per_patch = static_cast<size_t>(nu * nv);
  const size_t total = per_patch * layout_.patches.size();
  mesh->positions.resize(3 * total);
  mesh->normals.resize(3 * total);
  // The triangles are made on the first call for a mesh, or when it was last filled at another
  // tessellation (so one mesh may be re-used across levels of detail).
  const bool topology = mesh->ranges.size() != layout_.patches.size() ||
                        mesh->steps_u != steps_u_ || mesh->steps_v != steps_v_;
  if (topology) {
    mesh->ranges.clear();
    mesh->indices.clear();
    mesh->steps_u = steps_u_;
    mesh->steps_v = steps_v_;
  }
  std::vector<Vec3> q, qu;  // the net contracted over u: rows x nu
  for (size_t pi = 0; pi < layout_.patches.size(); ++pi) {
    const PatchLayout& layout = layout_.patches[pi];
    const BezierPatch net = ControlNet(layout, nodes);
    const Table& tu = TableFor(net.cols - 1, true);
    const Table& tv = TableFor(net.rows - 1, false);
    q.assign(static_cast<size_t>(net.rows * nu), Vec3::Zero());
    qu.assign(q.size(), Vec3::Zero());
    for (int j = 0; j < net.rows; ++j)
      for (int i = 0; i < nu; ++i)
        for (int k = 0; k < net.cols; ++k) {
          const size_t t = static_cast<size_t>(i * net.cols + k);
          q[static_cast<size_t>(j * nu + i)] += tu.b[t] * net.at(j, k);
          qu[static_cast<size_t>(j * nu + i)] += tu.db[t] * net.at(j, k);
        }
    const size_t base = pi * per_patch;
    for (int jv = 0; jv < nv; ++jv)
      for (int i = 0; i < nu; ++i) {
        Vec3 p = Vec3::Zero(), pu = Vec3::Zero(), pv = Vec3::Zero();
        for (int j = 0; j < net.rows; ++j) {
          const size_t t = static_cast<size_t>(jv * net.rows + j);
          const Vec3& qq = q[static_cast<size_t>(j * nu + i)];
          p += tv.b[t] * qq;
          pu += tv.b[t] * qu[static_cast<size_t>(j * nu + i)];
          pv += tv.db[t] * qq;
        }
        Vec3 n = pu.cross(pv);
        // A pole (the nose: a whole row of the net at one point) has dP/du = 0 there; its
        // normal is the limit from inside the patch, taken one small step away.
        const double scale = std::max(pu.squaredNorm(), pv.squaredNorm());
        if (n.squaredNorm() <= 1e-16 * scale * scale) {
          const double u = static_cast<double>(i) / steps_u_,
                       v = static_cast<double>(jv) / steps_v_;
          const PatchSample s =
              render::Evaluate(net, std::clamp(u, 1e-4, 1 - 1e-4), std::clamp(v, 1e-4, 1 - 1e-4));
          n = s.pu.cross(s.pv);
        }
        n *= layout.normal_sign / std::max(n.norm(), 1e-300);
        const size_t vtx = base + static_cast<size_t>(jv * nu + i);
        for (int c = 0; c < 3; ++c) {
          mesh->positions[3 * vtx + static_cast<size_t>(c)] = static_cast<float>(p[c]);
          mesh->normals[3 * vtx + static_cast<size_t>(c)] = static_cast<float>(n[c]);
        }
      }
    if (topology) {
      SkinMesh::Range r;
      r.first_vertex = static_cast<int>(base);
      r.num_vertices = static_cast<int>(per_patch);
      r.first_index = static_cast<int>(mesh->indices.size());
      r.kind = layout.kind;
      // Two triangles per grid cell, wound counter-clockwise seen from the normal's side.
      for (int jv = 0; jv < steps_v_; ++jv)
        for (int i = 0; i < steps_u_; ++i) {
          const auto a = static_cast<std::uint32_t>(base + static_cast<size_t>(jv * nu + i));
          const std::uint32_t b = a + 1, c = a + static_cast<std::uint32_t>(nu), d = c + 1;
          if (layout.normal_sign > 0)
            mesh->indices.insert(mesh->indices.end(), {a, b, d, a, d, c});
          else
            mesh->indices.insert(mesh->indices.end(), {a, d, b, a, c, d});
        }
      r.num_indices = static_cast<int>(mesh->indices.size()) - r.first_index;
      mesh->ranges.push_back(r);
    }
  }
}

}  // namespace fish::render
