# Physics runs of whole plans (each a few seconds of wall time on one core).
mortar_test(sim_test
  SOURCES simulate_test.cpp
  DEPENDS mortar::sim
  LABELS slow)

# The paper's wall conversation on the ABB and UR example scenes, planned and simulated.
mortar_test(sim_robots_wall_test
  SOURCES robots_wall_test.cpp
  DEPENDS mortar::sim mortar::session
  LABELS slow)

# Issue 14: a quarter-circle wall, a ring, a pyramid, stairs and a racked end, each from its
# sentence: planned, exported to KRL and read back, and standing in MuJoCo.
mortar_test(sim_curves_test
  SOURCES curves_test.cpp
  DEPENDS mortar::sim mortar::session mortar::export
  LABELS slow)
