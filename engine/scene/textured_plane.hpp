#pragma once
#include "scene/scene.hpp"

namespace tessera {

// The texture-filtering test scene (built-in name "plane"): a textured ground plane running to
// the horizon, 2 km deep, seen from eye height. Near the camera a texel covers many pixels
// (magnification), near the horizon a pixel covers hundreds of texels along the view and few
// across it (minification, strongly anisotropic): every filter's weak point is on screen.
// The texture is a 256 x 256 sRGB pattern (checks of 16 texels, one-texel lines every 32,
// a colour ramp) repeated every 2 m, read through glTF's default sampler (trilinear, repeat).
Scene make_textured_plane();

}  // namespace tessera
