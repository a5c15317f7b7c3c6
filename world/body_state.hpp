// SimRip — reading and writing an ODE body's state without losing a bit.
#pragma once

#include <ode/ode.h>

#include "world/world_state.hpp"

namespace simrip {

static_assert(sizeof(dReal) == sizeof(double), "SimRip needs ODE built in double precision");

BodyState ReadBody(dBodyID body);

//! Writes q and R exactly as stored: the setters re-normalise, which changes the last bits.
void WriteBody(dBodyID body, const BodyState& state);

}  // namespace simrip
