# Google Benchmark programs: every bench/bench_*.cpp is one executable.
# Pinocchio (the C++ headers of the `pin` wheel) is compiled into the same
# programs when MOBMAN_PIN_PREFIX points at the wheel's cmeel.prefix, e.g.
#   -DMOBMAN_PIN_PREFIX=$(.venv/bin/python -c "import cmeel; print(cmeel.__path__[0])")/../cmeel.prefix
# It is used header-only (no PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION, no
# libpinocchio_*.so), so it is compiled with exactly mobman's flags.
find_package(benchmark REQUIRED)
set(MOBMAN_PIN_PREFIX "" CACHE PATH "cmeel.prefix of the pin wheel (Pinocchio headers), empty: no Pinocchio")

if(MOBMAN_PIN_PREFIX AND NOT EXISTS ${MOBMAN_PIN_PREFIX}/include/pinocchio/algorithm/kinematics.hpp)
  message(FATAL_ERROR "MOBMAN_PIN_PREFIX=${MOBMAN_PIN_PREFIX}: no Pinocchio headers there (pip install pin, "
                      "then pass <site-packages>/cmeel.prefix)")
endif()

# The flags mobman and the header-only peers are compiled with, reported in
# the benchmark context (bench/compare.py prints them).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _mobman_bt)
set(MOBMAN_BENCH_FLAGS "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_mobman_bt}}")
if(MOBMAN_NATIVE)
  string(APPEND MOBMAN_BENCH_FLAGS " -march=native -DEIGEN_MAX_ALIGN_BYTES=16")
endif()
string(STRIP "${MOBMAN_BENCH_FLAGS}" MOBMAN_BENCH_FLAGS)

file(GLOB MOBMAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${MOBMAN_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE mobman_core benchmark::benchmark)
  target_include_directories(${name} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  # The tests' KDL helpers (kdl_support.hpp): the peers are checked as the tests check them.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/cpp)
  target_compile_definitions(${name} PRIVATE
    MOBMAN_LWA3_URDF="${PROJECT_SOURCE_DIR}/python/mobman/data/lwa3.urdf"
    MOBMAN_BENCH_FLAGS="${MOBMAN_BENCH_FLAGS}")
  if(MOBMAN_PIN_PREFIX)
    target_include_directories(${name} SYSTEM PRIVATE ${MOBMAN_PIN_PREFIX}/include)
    target_compile_definitions(${name} PRIVATE MOBMAN_HAVE_PINOCCHIO
      BOOST_MPL_LIMIT_LIST_SIZE=30 BOOST_MPL_LIMIT_VECTOR_SIZE=30
      BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS BOOST_FUSION_INVOKE_MAX_ARITY=12)
  endif()
endforeach()
