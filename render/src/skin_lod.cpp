#include "fish/render/skin_lod.h"

#include <algorithm>
#include <cmath>

namespace fish::render {

void ChooseTessellation(const std::vector<double>& length_px, int fixed, std::vector<int>* steps) {
  steps->assign(length_px.size(), 0);
  const bool one = length_px.size() == 1;
  double triangles = 0;
  for (size_t i = 0; i < length_px.size(); ++i) {
    if (length_px[i] < 0) continue;
    int s = fixed;
    if (fixed <= 0 && one) s = kDefaultTessellation;
    if (fixed <= 0 && !one)
      s = std::clamp(static_cast<int>(std::ceil(length_px[i] / kPixelsPerStep)), kMinTessellation,
                     kDefaultTessellation);
    (*steps)[i] = s;
    triangles += SkinTriangles(s);
  }
  if (fixed > 0 || one || triangles <= kTriangleBudget) return;
  const double scale = std::sqrt(kTriangleBudget / triangles);
  for (int& s : *steps)
    if (s > 0) s = std::max(kMinTessellation, static_cast<int>(std::floor(s * scale)));
}

}  // namespace fish::render
