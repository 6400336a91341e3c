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
