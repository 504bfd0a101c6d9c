# Each folder here with a CMakeLists.txt is a plug-in (see cmake/duet_plugin.cmake).
# DUET_PLUGINS picks a subset, e.g. -DDUET_PLUGINS="midi;danceplan" while working on one.
set(DUET_PLUGINS "midi;danceplan;stepspace;ik;viewer" CACHE STRING "The plug-ins to build")
foreach(name ${DUET_PLUGINS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/CMakeLists.txt)
    add_subdirectory(${name})
  endif()
endforeach()
