#include "fish/sim/water_force.h"

#include <algorithm>

#include "avx2.h"
#include "fish/sim/face_geometry.h"

namespace fish::sim {

const char* WaterModelName(WaterModel model) {
  switch (model) {
    case WaterModel::kTu:
      return "tu";
    case WaterModel::kLighthill:
      return "lighthill";
    case WaterModel::kTaylor:
      return "taylor";
  }
  return "?";
}

std::optional<WaterModel> ParseWaterModel(std::string_view name) {
  for (const WaterModel m : {WaterModel::kTu, WaterModel::kLighthill, WaterModel::kTaylor})
    if (name == WaterModelName(m)) return m;
  return std::nullopt;
}

const char* SkinFrictionLawName(SkinFrictionLaw law) {
  switch (law) {
    case SkinFrictionLaw::kLaminar:
      return "laminar";
    case SkinFrictionLaw::kTurbulent:
      return "turbulent";
    case SkinFrictionLaw::kIttc1957:
      return "ittc1957";
  }
  return "?";
}

std::optional<SkinFrictionLaw> ParseSkinFrictionLaw(std::string_view name) {
  for (const SkinFrictionLaw l :
       {SkinFrictionLaw::kLaminar, SkinFrictionLaw::kTurbulent, SkinFrictionLaw::kIttc1957})
    if (name == SkinFrictionLawName(l)) return l;
  return std::nullopt;
}

namespace {

// Each distinct corner's share of the face's force (FaceWaterForce, the face's velocity its
// corners' mean less the current): the reference's body, and the AVX2 kernel's for the faces
// after its last full register.
inline Vec3 FaceShare(const Face& face, const NodeMatrix& x, const NodeMatrix& v,
                      const WaterParams& water) {
  const Vec3 relative_velocity = FaceMean(v, face) - water.current;
  const Vec3 f = FaceWaterForce(FaceAreaVector(x, face), relative_velocity, water.viscosity);
  return DivideByCount(f, face.num_corners);
}

#ifdef FISH_AVX2
// ComputeWaterForcesReference four faces at a time: the nodes' positions and velocities copied
// into rows of four doubles (x, y, z, 0); each face's corner differences and mean velocity less
// the current in rows, in the reference's order (((v0 + v1) + v2) [+ v3], times 1/4 or over 3);
// then, four faces to a register, the area vector (1/2 times Eigen's cross product), A (n . v),
// |v|, |A n| and the force (((-mu |v|) A (n . v)) / |A n|) A n where A (n . v) > 0, else +0, and
// each corner's share; the shares added to the corners one face after another, as the reference
// adds them: the same bits.
__attribute__((target("avx2"))) void ComputeWaterForcesAvx2(const FishModel& model,
                                                            const NodeMatrix& x,
                                                            const NodeMatrix& v,
                                                            const WaterParams& water,
                                                            NodeMatrix& water_force) {
  const int num_nodes = model.num_nodes();
  alignas(32) double x4[4 * kMaxPaddedNodes], v4[4 * kMaxPaddedNodes], f4[4 * kMaxPaddedNodes];
  PadRows(x, x4);
  PadRows(v, v4);
  std::fill(f4, f4 + 4 * num_nodes, 0.0);
  // The current as (x, y, z, 0), loaded from memory: _mm256_set_pd with a zero lane compiles to
  // a register-to-register vmovq that valgrind 3.19 cannot decode (tools/reliability.sh runs it).
  alignas(32)
      const double current4[4] = {water.current.x(), water.current.y(), water.current.z(), 0.0};
  const __m256d current = _mm256_load_pd(current4);
  const __m256d quarter = _mm256_set1_pd(0.25), three = _mm256_set1_pd(3.0);
  const __m256d half = _mm256_set1_pd(0.5), minus_mu = _mm256_set1_pd(-water.viscosity);
  const __m256d zero = _mm256_setzero_pd();
  const Face* faces = model.faces.data();
  const int n = static_cast<int>(model.faces.size()), full = n - n % 4;
  auto at = [](const double* rows4, int k) { return rows4 + 4 * k; };
  for (int f0 = 0; f0 < full; f0 += 4) {
    const Face* g = faces + f0;
    __m256d d02[4], d13[4], rel[4];
    for (int b = 0; b < 4; ++b) {
      const auto& c = g[b].corners;
      d02[b] = _mm256_sub_pd(_mm256_load_pd(at(x4, c[2])), _mm256_load_pd(at(x4, c[0])));
      d13[b] = _mm256_sub_pd(_mm256_load_pd(at(x4, c[3])), _mm256_load_pd(at(x4, c[1])));
      __m256d sum = _mm256_add_pd(_mm256_load_pd(at(v4, c[0])), _mm256_load_pd(at(v4, c[1])));
      sum = _mm256_add_pd(sum, _mm256_load_pd(at(v4, c[2])));
      const __m256d mean =
          g[b].num_corners == 4
              ? _mm256_mul_pd(_mm256_add_pd(sum, _mm256_load_pd(at(v4, c[3]))), quarter)
              : _mm256_div_pd(sum, three);
      rel[b] = _mm256_sub_pd(mean, current);
    }
    __m256d p[3], q[3], w[3];
    RowsToColumns(d02, p);
    RowsToColumns(d13, q);
    RowsToColumns(rel, w);
    const __m256d area_vector[3] = {
        _mm256_mul_pd(half, _mm256_sub_pd(_mm256_mul_pd(p[1], q[2]), _mm256_mul_pd(p[2], q[1]))),
        _mm256_mul_pd(half, _mm256_sub_pd(_mm256_mul_pd(p[2], q[0]), _mm256_mul_pd(p[0], q[2]))),
        _mm256_mul_pd(half, _mm256_sub_pd(_mm256_mul_pd(p[0], q[1]), _mm256_mul_pd(p[1], q[0])))};
    const __m256d* a = area_vector;
    const __m256d flux = Dot3(a[0], a[1], a[2], w[0], w[1], w[2]);
    const __m256d speed = _mm256_sqrt_pd(Dot3(w[0], w[1], w[2], w[0], w[1], w[2]));
    const __m256d area = _mm256_sqrt_pd(Dot3(a[0], a[1], a[2], a[0], a[1], a[2]));
    const __m256d facing = _mm256_cmp_pd(flux, zero, _CMP_GT_OQ);
    const __m256d factor = _mm256_div_pd(_mm256_mul_pd(_mm256_mul_pd(minus_mu, speed), flux), area);
    const __m256d quad = _mm256_castsi256_pd(
        _mm256_set_epi64x(g[3].num_corners == 4 ? -1 : 0, g[2].num_corners == 4 ? -1 : 0,
                          g[1].num_corners == 4 ? -1 : 0, g[0].num_corners == 4 ? -1 : 0));
    // Each corner's share: a quarter of a quad's force, a third (a division) of a triangle's.
    const bool all_quads = _mm256_movemask_pd(quad) == 0xf;
    __m256d share[3];
    for (int c = 0; c < 3; ++c) {
      const __m256d force = _mm256_blendv_pd(zero, _mm256_mul_pd(factor, a[c]), facing);
      share[c] = _mm256_mul_pd(force, quarter);
      if (!all_quads) share[c] = _mm256_blendv_pd(_mm256_div_pd(force, three), share[c], quad);
    }
    __m256d rows[4];
    ColumnsToRows(share, rows);
    for (int b = 0; b < 4; ++b) {
      for (int k = 0; k < g[b].num_corners; ++k) {
        double* fk = f4 + 4 * g[b].corners[k];
        _mm256_store_pd(fk, _mm256_add_pd(_mm256_load_pd(fk), rows[b]));
      }
    }
  }
  for (int f = full; f < n; ++f) {  // the faces left over, in the reference's operations
    const Vec3 share = FaceShare(faces[f], x, v, water);
    for (int k = 0; k < faces[f].num_corners; ++k)
      for (int a = 0; a < 3; ++a) f4[4 * faces[f].corners[k] + a] += share[a];
  }
  UnpadRows(f4, num_nodes, water_force);
}
#endif

}  // namespace

void ComputeWaterForcesReference(const FishModel& model, const NodeMatrix& positions,
                                 const NodeMatrix& velocities, const WaterParams& water,
                                 NodeMatrix& water_force) {
  water_force.setZero();
  if (water.viscosity == 0) return;
  for (const Face& face : model.faces) {
    const Vec3 share = FaceShare(face, positions, velocities, water);
    for (int k = 0; k < face.num_corners; ++k)
      water_force.row(face.corners[k]) += share.transpose();
  }
}

void ComputeWaterForces(const FishModel& model, const NodeMatrix& positions,
                        const NodeMatrix& velocities, const WaterParams& water,
                        NodeMatrix& water_force) {
#ifdef FISH_AVX2
  if (water.viscosity != 0 && ProcessorHasAvx2() && model.num_nodes() <= kMaxPaddedNodes) {
    ComputeWaterForcesAvx2(model, positions, velocities, water, water_force);
    return;
  }
#endif
  ComputeWaterForcesReference(model, positions, velocities, water, water_force);
}

}  // namespace fish::sim
