#pragma once
/// \file
/// Level of detail of the skins (docs/display.md "Many fish"): how finely each fish's skin is
/// tessellated in a frame. One fish keeps the default 20 steps per patch (Tu's 0.05), so
/// single-fish pictures are unchanged. With several fish each gets its own level from its size on
/// screen, so a school seen whole costs little and a fish near the camera keeps its detail, under a
/// triangle budget for the frame. --tessellation N overrides it (every fish at N).

#include <vector>

namespace fish::render {

/// Grid steps per patch of a lone fish (and the most any fish gets automatically).
inline constexpr int kDefaultTessellation = 20;
/// The fewest automatic steps per patch (3: the skin still reads as a rounded fish).
inline constexpr int kMinTessellation = 3;
/// Projected body length, pixels, per automatic grid step (a head patch, 0.4 body lengths, then
/// has grid cells of about 8 pixels).
inline constexpr double kPixelsPerStep = 20;
/// The most skin triangles of a frame with automatic levels (12 patches x 2 steps^2 per fish).
/// Measured on llvmpipe (docs/display.md "Many fish"): 100 fish at 3 steps (21,600 triangles) draw
/// at 45-60 frames/s at 1280x720, while past about 30,000 a frame's cost jumps 2-4 fold, nearly
/// all of it in the driver's own thread (probably its binned scene outgrowing llvmpipe's fixed
/// scene memory; not verified in Mesa's source).
inline constexpr double kTriangleBudget = 30000;

/// Triangles of one skin at steps per patch (both directions): 24 steps^2.
inline int SkinTriangles(int steps) { return 24 * steps * steps; }

/// Every fish's steps per patch for one frame into steps (resized to length_px's size).
/// length_px[i] is fish i's body length on screen, pixels, or a negative number when it is out
/// of view (steps 0: not tessellated, not drawn). fixed > 0 (--tessellation): every fish in
/// view gets fixed. Otherwise one fish gets kDefaultTessellation; several get
/// clamp(ceil(length_px / kPixelsPerStep), kMinTessellation, kDefaultTessellation) each, and if
/// their triangles add up to more than kTriangleBudget, every level is scaled by
/// sqrt(budget / total) (rounded down, at least kMinTessellation).
void ChooseTessellation(const std::vector<double>& length_px, int fixed, std::vector<int>* steps);

}  // namespace fish::render
