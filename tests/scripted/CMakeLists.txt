# SimRip — tests of the scripted scenarios, each built through the scenario registry.
set(SIMRIP_TEST_LIBS simrip_scripted simrip_tabletop)
simrip_test(simrip_scripted_tests
  scripted_scenario_test.cpp
)
