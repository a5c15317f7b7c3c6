#include "world/ordered_pairs.hpp"

namespace simrip {

void TagGeom(dGeomID geom, std::uint64_t key) {
  dGeomSetData(geom, reinterpret_cast<void*>(static_cast<std::uintptr_t>(key)));
}

std::uint64_t KeyOf(dGeomID geom) { return reinterpret_cast<std::uintptr_t>(dGeomGetData(geom)); }

}  // namespace simrip
