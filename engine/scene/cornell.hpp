#pragma once
#include "scene/scene.hpp"

namespace tessera {

// The Cornell Box as published by the Cornell University Program of Computer Graphics
// (graphics.cornell.edu/online/box/data.html), converted from millimetres to metres.
Scene make_cornell_box();

}  // namespace tessera
