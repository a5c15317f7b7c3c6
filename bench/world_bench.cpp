// SimRip bench — one step of the mental model against a bare ODE world of the same bodies
// (the reference ceiling of docs/BENCHMARKS.md: 20 spheres + a 7-link arm with contacts).
#include <benchmark/benchmark.h>
#include <ode/ode.h>

#include <vector>

#include "world/codec.hpp"
#include "tabletop/scenario_registry.hpp"
#include "world/world.hpp"

namespace simrip {
namespace {

constexpr int kWarmupTicks = 200;

//! The reference scenario's world after its objects have settled in, and the script driving it.
struct WarmWorld {
  WorldModel model;
  World world{model};
  std::unique_ptr<ScriptedScenario> script = MakeScriptedScenario("reference", 1, model);
  std::vector<Event> events;
  Tick tick = 1;
  WarmWorld() {
    for (; tick <= kWarmupTicks; ++tick) world.Step(script->InputFor(tick), events);
  }
};

static void BM_MentalModelStep(benchmark::State& state) {
  WarmWorld warm;
  for (auto _ : state) {
    warm.events.clear();
    warm.world.Step(warm.script->InputFor(warm.tick++), warm.events);
  }
  state.counters["real_time_x"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * warm.model.dt_seconds(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MentalModelStep)->Unit(benchmark::kMicrosecond);

struct BareContacts {
  dWorldID world;
  dJointGroupID group;
};

void BareNear(void* data, dGeomID a, dGeomID b) {
  auto* bare = static_cast<BareContacts*>(data);
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  const bool dynamic_a = ba && !dBodyIsKinematic(ba), dynamic_b = bb && !dBodyIsKinematic(bb);
  if (!dynamic_a && !dynamic_b) return;
  dContact contacts[4];
  const int n = dCollide(a, b, 4, &contacts[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    contacts[i].surface.mode = dContactBounce | dContactSoftCFM | dContactApprox1;
    contacts[i].surface.mu = 0.6;
    contacts[i].surface.bounce = 0.3;
    contacts[i].surface.soft_cfm = 1e-5;
    dJointAttach(dJointCreateContact(bare->world, bare->group, &contacts[i]), ba, bb);
  }
}

//! The ceiling: bare ODE, 20 spheres rolling on a table box, 7 kinematic links, quickstep.
static void BM_BareOdeStep(benchmark::State& state) {
  dInitODE2(0);
  dWorldID world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, -9.81);
  dSpaceID space = dHashSpaceCreate(nullptr);
  dJointGroupID group = dJointGroupCreate(0);
  dGeomID table = dCreateBox(space, 0.9, 1.2, 0.05);
  dGeomSetPosition(table, 0, 0, -0.025);
  for (int i = 0; i < 20; ++i) {
    dBodyID body = dBodyCreate(world);
    dMass mass;
    dMassSetSphereTotal(&mass, 0.1, 0.03);
    dBodySetMass(body, &mass);
    dBodySetPosition(body, -0.3 + 0.15 * (i % 5), -0.45 + 0.3 * (i / 5), 0.03);
    dBodySetLinearVel(body, 0.1 * ((i % 3) - 1), 0.1 * ((i % 2) - 0.5), 0);
    dGeomSetBody(dCreateSphere(space, 0.03), body);
  }
  for (int i = 0; i < 7; ++i) {
    dBodyID link = dBodyCreate(world);
    dBodySetKinematic(link);
    dBodySetPosition(link, -0.6, 0, 0.1 + 0.15 * i);
    dGeomSetBody(dCreateCylinder(space, 0.03, 0.12), link);
  }
  BareContacts bare{world, group};
  for (auto _ : state) {
    dSpaceCollide(space, &bare, &BareNear);
    dWorldQuickStep(world, 0.01);
    dJointGroupEmpty(group);
  }
  dJointGroupDestroy(group);
  dSpaceDestroy(space);
  dWorldDestroy(world);
}
BENCHMARK(BM_BareOdeStep)->Unit(benchmark::kMicrosecond);

static void BM_SaveAndEncodeState(benchmark::State& state) {
  WarmWorld warm;
  std::size_t bytes = 0;
  for (auto _ : state) {
    Bytes encoded = EncodeState(warm.world.Save());
    bytes = encoded.size();
    benchmark::DoNotOptimize(encoded.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_SaveAndEncodeState)->Unit(benchmark::kMicrosecond);

static void BM_RestoreIntoPooledWorld(benchmark::State& state) {
  WarmWorld warm;
  const Bytes snapshot = EncodeState(warm.world.Save());
  World pooled(warm.model);
  for (auto _ : state) pooled.Restore(DecodeState(snapshot).value());
}
BENCHMARK(BM_RestoreIntoPooledWorld)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace simrip

BENCHMARK_MAIN();
