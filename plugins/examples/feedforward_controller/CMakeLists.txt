# An out-of-tree whole-vehicle controller plugin, built against an installed ntrailer SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/ntrailer/install && cmake --build build
#   ntrailer run sim.yaml --plugin-path build/plugins --set 'controller={plugin: feedforward, sample_period: 0.001}'
#   controller_conformance --plugin build/plugins/libntrailer_controller_feedforward.so
cmake_minimum_required(VERSION 3.20)
project(feedforward_controller LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(ntrailer 0.1 CONFIG REQUIRED)

ntrailer_add_plugin(controller feedforward feedforward.cpp)
