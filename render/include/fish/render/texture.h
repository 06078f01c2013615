#pragma once
/// \file
/// The default fish texture, generated in code so nothing needs downloading: a side view in the
/// skin's texture coordinates (SkinTessellator: s nose to tail, t top to bottom), painted from
/// the rest skin's own silhouette. Countershaded (dark back, silver flank, white belly), with a
/// lateral line, dark spots on the upper flank, a gill arc, an eye, and rayed orange fins.

#include "fish/render/image.h"
#include "fish/render/skin_mesh.h"

namespace fish::render {

/// Paints the default texture (RGBA, width x height pixels) for a rest-pose mesh of the skin.
Image GenerateFishTexture(const SkinMesh& rest_mesh, int width = 1024, int height = 512);

}  // namespace fish::render
