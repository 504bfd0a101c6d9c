# ik: the analytic 7-DOF arm, the two-bone leg (service "duet.ik.leg/1") and joined hands from
# a danceplan. Domain code in duet_ik_core (Lua-free, unit tested); the module holds the entry,
# the service table and the Lua bindings.
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

add_library(duet_ik_core STATIC
  arm.cpp
  swivel_limits.cpp
  leg.cpp
  blend.cpp
  hands.cpp
  service.cpp
)
target_link_libraries(duet_ik_core PUBLIC libduet)
target_include_directories(duet_ik_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GLM_INCLUDE_DIR})

duet_add_plugin(ik
  SOURCES plugin.cpp wrap_ik.cpp
  LIBS duet_ik_core)
