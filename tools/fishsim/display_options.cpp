#include "fishsim/display_options.h"

#include <cstdio>
#include <iostream>

#include "fish/render/skin_lod.h"
#include "fish/render/texture.h"
#include "fishsim/cli_options.h"

namespace fishsim {

void AddDisplayOptions(CLI::App* cmd, DisplayOptions& o) {
  cmd->add_option("--size", o.size,
                  "picture or window size WIDTHxHEIGHT, pixels, each 16-8192 (even for video)")
      ->capture_default_str();
  cmd->add_option("--view", o.view,
                  "camera: side (from +z, the fish's right at the start: nose to the right while "
                  "it heads along +x), top (from above: x to the right, -z up, a left turn turns "
                  "counter-clockwise), front (from +x), all three fixed in the world, or follow "
                  "(behind and above, turning with the fish); all keep the centre of mass in the "
                  "middle. With several fish, side, top and front frame the whole school (the "
                  "mean centre of mass in the middle) and follow follows fish 0")
      ->check(CLI::IsMember({"side", "top", "front", "follow"}))
      ->capture_default_str();
  cmd->add_option("--distance", o.distance_bl,
                  "camera distance from the centre of mass, body lengths (default: 1.6 for one "
                  "fish and for follow; with several fish, the distance at which the sphere "
                  "holding every fish fits the picture)")
      ->check(Positive());
  cmd->add_option("--texture", o.texture_file,
                  "skin texture, PNG or JPEG: a side view of a fish, nose to the left, filling "
                  "the picture (default: a texture generated in code)");
  cmd->add_option("--samples", o.samples,
                  "multisampling anti-aliasing samples, 1 = off; default: render 4 for a picture "
                  "and 1 for video, view 1 (4 costs about 2x the frame time on llvmpipe)")
      ->check(CLI::Range(1, 16));
  const std::string lod =
      "grid steps per Bezier patch along each parameter for every fish (20 = Tu's 0.05 steps, " +
      std::to_string(fish::render::SkinTriangles(20)) +
      " triangles a fish). Default: " + std::to_string(fish::render::kDefaultTessellation) +
      " for one fish; with several, each fish in view gets ceil(its body length on screen in "
      "pixels / " +
      std::to_string(static_cast<int>(fish::render::kPixelsPerStep)) + "), " +
      std::to_string(fish::render::kMinTessellation) + " to " +
      std::to_string(fish::render::kDefaultTessellation) +
      ", chosen every frame, all scaled down together when the frame would pass " +
      std::to_string(static_cast<int>(fish::render::kTriangleBudget)) +
      " triangles; fish out of view are not drawn";
  cmd->add_option("--tessellation", o.tessellation, lod)->check(CLI::Range(1, 100));
  cmd->add_flag("--wireframe", o.wireframe, "draw the skin's triangles as lines");
  cmd->add_flag("--no-fins", o.no_fins, "hide the dorsal, anal and pectoral fins");
  cmd->add_flag("--no-texture", o.no_texture, "a plain grey skin");
  cmd->add_flag("--no-floor", o.no_floor, "hide the floor grid (one body length per square)");
  cmd->add_flag("--nodes", o.nodes,
                "overlay the nodes and units (cross grey, other green, muscles blue to red by "
                "activation)");
  cmd->add_flag("--trail", o.trail, "draw the path of the centre of mass (of every fish)");
}

bool ResolveDisplayOptions(DisplayOptions& o, const char* command) {
  int w = 0, h = 0;
  char rest = 0;
  if (std::sscanf(o.size.c_str(), "%dx%d%c", &w, &h, &rest) != 2 || w < kMinPictureSide ||
      h < kMinPictureSide || w > kMaxPictureSide || h > kMaxPictureSide) {
    std::cerr << "fishsim " << command << ": --size " << o.size
              << ": expected WIDTHxHEIGHT in pixels, each 16 to 8192 (e.g. 1280x720)\n";
    return false;
  }
  o.width = w;
  o.height = h;
  o.view_mode = *fish::render::ParseViewMode(o.view);  // checked by CLI11
  return true;
}

std::optional<fish::render::Image> LoadSkinTexture(const DisplayOptions& o,
                                                   const fish::render::SkinMesh& rest_mesh) {
  if (o.texture_file.empty()) return fish::render::GenerateFishTexture(rest_mesh);
  auto im = fish::render::LoadImage(o.texture_file);
  if (!im.ok()) {
    std::cerr << "fishsim: --texture " << im.error().message << "\n";
    return std::nullopt;
  }
  return im.value();
}

}  // namespace fishsim
