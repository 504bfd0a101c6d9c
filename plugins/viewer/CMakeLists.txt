duet_add_plugin(viewer SOURCES plugin.cpp)
