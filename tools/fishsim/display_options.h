#pragma once
// Options shared by fishsim render and fishsim view: picture size, view, skin texture and what
// to draw.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "fish/render/camera.h"
#include "fish/render/gl/renderer.h"
#include "fish/render/image.h"
#include "fish/render/skin_mesh.h"

namespace fishsim {

/// Smallest and largest picture or window side, pixels.
constexpr int kMinPictureSide = 16;
constexpr int kMaxPictureSide = 8192;

/// Values of the display options.
struct DisplayOptions {
  std::string size = "1280x720";  ///< WIDTHxHEIGHT, pixels.
  std::string view = "side";      ///< side, top, front or follow.
  std::string texture_file;       ///< PNG or JPEG; empty = the generated default texture.
  /// Camera distance, body lengths; 0 = automatic (CameraDistanceBl: 1.6 for one fish and for
  /// follow, the distance that frames the whole school otherwise).
  double distance_bl = 0;
  /// Grid steps per patch along u and v for every fish; 0 = automatic (ChooseTessellation: 20
  /// for one fish, by each fish's size on screen for several).
  int tessellation = 0;
  int samples = 0;  ///< Multisampling (1 = off, 0 = 4 for a picture, 1 for video).
  bool no_texture = false, no_fins = false, no_floor = false;
  bool wireframe = false, nodes = false, trail = false;

  int width = 0, height = 0;                                         ///< Parsed from size.
  fish::render::ViewMode view_mode = fish::render::ViewMode::kSide;  ///< Parsed from view.

  /// The draw switches.
  fish::render::gl::DrawOptions Draw() const {
    fish::render::gl::DrawOptions d;
    d.texture = !no_texture;
    d.fin_tint = texture_file.empty();
    d.fins = !no_fins;
    d.floor = !no_floor;
    d.wireframe = wireframe;
    d.nodes = nodes;
    d.trail = trail;
    return d;
  }
};

/// Adds --size, --view, --texture, --distance, --samples and the draw flags.
void AddDisplayOptions(CLI::App* cmd, DisplayOptions& o);

/// Parses size and view into width, height and view_mode; on error prints one message naming
/// the option and returns false.
bool ResolveDisplayOptions(DisplayOptions& o, const char* command);

/// The skin texture: the file's, or the default one painted for the rest mesh. On error prints
/// the message (FILE: why) and returns nullopt.
std::optional<fish::render::Image> LoadSkinTexture(const DisplayOptions& o,
                                                   const fish::render::SkinMesh& rest_mesh);

}  // namespace fishsim
