// SimRip — collision candidates in an order that does not depend on ODE's space lists.
// ODE's spaces reorder geoms as they move, so the pairs dSpaceCollide reports come in an order
// that depends on history; a restored world would see another order and diverge. Each geom
// carries a fixed key, and pairs come out sorted by key, smaller key first. The mental model
// and the plant both collide this way.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <ode/ode.h>

namespace simrip {

void TagGeom(dGeomID geom, std::uint64_t key);
std::uint64_t KeyOf(dGeomID geom);

struct GeomPair {
  std::uint64_t key_a, key_b;  //!< key_a < key_b
  dGeomID a, b;
};

//! The near pairs of `space` that `keep(pair)` accepts, in key order.
template <typename Keep>
std::vector<GeomPair> NearPairsInKeyOrder(dSpaceID space, Keep keep) {
  struct Collect {
    Keep& keep;
    std::vector<GeomPair> pairs;
    static void OnNear(void* self, dGeomID a, dGeomID b) {
      auto& collect = *static_cast<Collect*>(self);
      GeomPair pair{KeyOf(a), KeyOf(b), a, b};
      if (pair.key_a > pair.key_b) pair = {pair.key_b, pair.key_a, b, a};
      if (collect.keep(pair)) collect.pairs.push_back(pair);
    }
  } collect{keep, {}};
  dSpaceCollide(space, &collect, &Collect::OnNear);
  std::sort(collect.pairs.begin(), collect.pairs.end(), [](const GeomPair& x, const GeomPair& y) {
    return std::pair(x.key_a, x.key_b) < std::pair(y.key_a, y.key_b);
  });
  return std::move(collect.pairs);
}

}  // namespace simrip
