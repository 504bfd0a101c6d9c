# stepspace: motion files, footstep detection, the step database and (later) synthesis.
# Domain code goes into duet_stepspace_core (add new .cpp files to the list below); the
# plug-in module holds only the entry and the Lua bindings.
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
# Eigen: the covariance square roots of the naturalness FIDs (naturalness_fid.cpp).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(duet_stepspace_core STATIC
  bvh.cpp
  contacts.cpp
  steps.cpp
  step_database.cpp
  procedural_steps.cpp
  footplan_convert.cpp footplan_csv.cpp example_clip.cpp step_warp.cpp leg_plant.cpp synthesis.cpp evaluate.cpp
  naturalness.cpp naturalness_fid.cpp
)
target_link_libraries(duet_stepspace_core PUBLIC libduet PRIVATE Eigen3::Eigen)
target_include_directories(duet_stepspace_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GLM_INCLUDE_DIR})

duet_add_plugin(stepspace
  SOURCES plugin.cpp wrap_Motion.cpp wrap_StepDatabase.cpp wrap_Footplan.cpp wrap_synthesis.cpp wrap_naturalness.cpp
  LIBS duet_stepspace_core)
