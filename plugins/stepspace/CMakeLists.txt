# stepspace: example steps from motion, and StepSpace synthesis from footplans (docs/architecture.md).
#  - motion/: footstep detection, steps, the step database, the procedural built-in steps;
#  - synthesis/: fitting and warping example steps onto a footplan, leg planting, evaluation and
#    the naturalness measures, the footplan CSV file.
# Domain code (both parts) goes into duet_stepspace_core; the plug-in module holds only the
# entry (plugin.cpp) and the Lua bindings (wrap_*.cpp; wrap_stepspace.cpp holds the module table).
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
# Eigen: the covariance square roots of the naturalness FIDs (naturalness_fid.cpp).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(duet_stepspace_core STATIC
  motion/contacts.cpp motion/steps.cpp motion/step_database.cpp motion/example_clip.cpp motion/procedural_steps.cpp
  synthesis/step_warp.cpp synthesis/leg_plant.cpp synthesis/synthesis.cpp synthesis/evaluate.cpp synthesis/footplan_csv.cpp
  synthesis/naturalness.cpp synthesis/naturalness_fid.cpp)
target_link_libraries(duet_stepspace_core PUBLIC libduet PRIVATE Eigen3::Eigen)
target_include_directories(duet_stepspace_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/motion ${CMAKE_CURRENT_SOURCE_DIR}/synthesis ${GLM_INCLUDE_DIR})

duet_add_plugin(stepspace
  SOURCES plugin.cpp wrap_stepspace.cpp wrap_Motion.cpp wrap_StepDatabase.cpp wrap_Footplan.cpp wrap_synthesis.cpp wrap_naturalness.cpp
  LIBS duet_stepspace_core)
