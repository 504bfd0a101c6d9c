# A duet plug-in built outside the duet tree, against an installed duet:
#   cmake -S examples/hello-plugin -B build-hello -DCMAKE_PREFIX_PATH=/where/duet/is/installed
#   cmake --build build-hello
#   duet --plugin-path build-hello -e 'print(require("hello").greet("you"))'
cmake_minimum_required(VERSION 3.25)
project(hello_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(duet REQUIRED)
set(DUET_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR})
duet_add_plugin(hello SOURCES hello.cpp)
