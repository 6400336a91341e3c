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

# The guard on MuJoCo's box-box collider (a private header of src/sim): a brick turned on a
# large table gets no phantom contact and stays put.
mortar_test(sim_box_contacts_test
  SOURCES box_contacts_test.cpp
  DEPENDS mortar::sim ${MORTAR_MUJOCO_LIBRARY}
  LABELS unit)
target_include_directories(sim_box_contacts_test PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
target_include_directories(sim_box_contacts_test SYSTEM PRIVATE ${MORTAR_MUJOCO_INCLUDE_DIR})
