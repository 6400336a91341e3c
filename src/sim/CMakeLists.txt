# Debian 12's mujoco::mujoco target lists a non-existent /usr/include/libqhull_r/, which CMake
# rejects; find the library and header directly instead.
find_library(MORTAR_MUJOCO_LIBRARY NAMES mujoco REQUIRED)
find_path(MORTAR_MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
mortar_module(sim
  SOURCES simulate.cpp box_contacts.cpp
  DEPENDS mortar::execute ${MORTAR_MUJOCO_LIBRARY})
target_include_directories(mortar_sim SYSTEM PRIVATE ${MORTAR_MUJOCO_INCLUDE_DIR})
