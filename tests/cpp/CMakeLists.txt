find_package(GTest REQUIRED)

file(GLOB MOBMAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(mobman_tests ${MOBMAN_TEST_SOURCES})
target_link_libraries(mobman_tests PRIVATE mobman_core GTest::gtest_main)
target_include_directories(mobman_tests SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(mobman_tests PRIVATE
  MOBMAN_LWA3_URDF="${PROJECT_SOURCE_DIR}/python/mobman/data/lwa3.urdf")
include(GoogleTest)
gtest_discover_tests(mobman_tests DISCOVERY_TIMEOUT 60)

# The C++ example is built against the installed package (find_package(mobman)),
# exactly as a user would: configure, build, run. MOBMAN_EXAMPLE_PREFIX names
# an installed package (make test: the pip-installed one in .venv); without it
# this build is installed into the build tree first. The sanitized build needs
# the former: the example is compiled without the sanitizers (its own CMake
# project), so it cannot link this build's instrumented library.
set(MOBMAN_EXAMPLE_PREFIX "" CACHE PATH "Installed mobman package the C++ example tests build against")
if(MOBMAN_EXAMPLE_PREFIX)
  set(MOBMAN_TEST_PREFIX ${MOBMAN_EXAMPLE_PREFIX})
elseif(MOBMAN_SANITIZE)
  return()
else()
  set(MOBMAN_TEST_PREFIX ${PROJECT_BINARY_DIR}/test-install)
  add_test(NAME example_install
    COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${MOBMAN_TEST_PREFIX})
  set_tests_properties(example_install PROPERTIES FIXTURES_SETUP example_installed)
endif()
add_test(NAME example_configure
  COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR}/examples/cpp -B ${PROJECT_BINARY_DIR}/example
          -DCMAKE_PREFIX_PATH=${MOBMAN_TEST_PREFIX} -DCMAKE_BUILD_TYPE=Release)
add_test(NAME example_build COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR}/example)
add_test(NAME example_run
  COMMAND ${PROJECT_BINARY_DIR}/example/lwa3_example ${MOBMAN_TEST_PREFIX}/share/mobman/lwa3.urdf)
set_tests_properties(example_configure PROPERTIES FIXTURES_REQUIRED example_installed FIXTURES_SETUP example_configured)
set_tests_properties(example_build PROPERTIES FIXTURES_REQUIRED example_configured FIXTURES_SETUP example_built)
set_tests_properties(example_run PROPERTIES FIXTURES_REQUIRED example_built PASS_REGULAR_EXPRESSION "flange at q=0: +0 +0 +1.2902")
# The real-time loop, briefly (its 60 s run and figures: bench/RESULTS.md); it fails on a heap
# allocation after the start.
add_test(NAME example_realtime_run
  COMMAND ${PROJECT_BINARY_DIR}/example/realtime_mobile_manipulator ${MOBMAN_TEST_PREFIX}/share/mobman 3)
set_tests_properties(example_realtime_run PROPERTIES FIXTURES_REQUIRED example_built
  PASS_REGULAR_EXPRESSION "heap allocations after the start: 0")
