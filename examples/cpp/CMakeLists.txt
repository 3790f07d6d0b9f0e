# A program built against the installed mobman package:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=.venv && cmake --build build-example
cmake_minimum_required(VERSION 3.20)
project(mobman_example LANGUAGES CXX)
find_package(mobman REQUIRED)
add_executable(lwa3_example lwa3_example.cpp)
target_link_libraries(lwa3_example PRIVATE mobman::core)
