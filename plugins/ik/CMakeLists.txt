# ik: the analytic 7-DOF arm and joined hands from a danceplan (ik.solve_leg is a binding of the
# model's leg solve, duet/two_bone.h). Domain code in duet_ik_core (Lua-free, unit tested); the
# module holds the entry and the Lua bindings.
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

add_library(duet_ik_core STATIC
  arm.cpp
  swivel_limits.cpp
  blend.cpp
  hands.cpp
  turn_lift.cpp
  clearance.cpp
)
target_link_libraries(duet_ik_core PUBLIC libduet)
target_include_directories(duet_ik_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GLM_INCLUDE_DIR})

duet_add_plugin(ik
  SOURCES plugin.cpp wrap_ik.cpp
  LIBS duet_ik_core)
