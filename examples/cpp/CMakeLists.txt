# Programs built against the installed mobman package:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=$PWD/.venv && cmake --build build-example
#   build-example/lwa3_example .venv/share/mobman/lwa3.urdf
#   build-example/realtime_mobile_manipulator .venv/share/mobman 60
# (an absolute prefix: CMake resolves a relative CMAKE_PREFIX_PATH against the
# source folder, here examples/cpp).
cmake_minimum_required(VERSION 3.20)
project(mobman_example LANGUAGES CXX)
find_package(mobman REQUIRED)
add_executable(lwa3_example lwa3_example.cpp)
target_link_libraries(lwa3_example PRIVATE mobman::core)
add_executable(realtime_mobile_manipulator realtime_mobile_manipulator.cpp)
target_link_libraries(realtime_mobile_manipulator PRIVATE mobman::core)
