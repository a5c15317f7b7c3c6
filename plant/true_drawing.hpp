// SimRip — the ground-truth tabletop as the renderer's drawing: what a camera really sees.
#pragma once

#include "plant/plant.hpp"
#include "render/drawing.hpp"

namespace simrip {

//! The table, the floor, every object in its true colour, Ripley's links, head and fingers,
//! and the user's head and hand, all where they really are.
render::Drawing TrueDrawing(const Plant& plant);

}  // namespace simrip
