# The stepspace plug-in's two parts (plugins/stepspace/motion, plugins/stepspace/synthesis), as tests/unit/stepspace.
add_subdirectory(motion)
add_subdirectory(synthesis)
