# Google Benchmark programs: every bench/bench_*.cpp is one executable.
# Pinocchio (the C++ headers of the `pin` wheel) is compiled into the same
# programs when MOBMAN_PIN_PREFIX points at the wheel's cmeel.prefix, e.g.
#   -DMOBMAN_PIN_PREFIX=$(.venv/bin/python -c "import cmeel; print(cmeel.__path__[0])")/../cmeel.prefix
# It is used header-only (no PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION, no
# libpinocchio_*.so), so it is compiled with exactly mobman's flags.
find_package(benchmark REQUIRED)
set(MOBMAN_PIN_PREFIX "" CACHE PATH "cmeel.prefix of the pin wheel (Pinocchio headers), empty: no Pinocchio")
# The whole-body benchmarks' robot is mobman.MobileManipulator.lwa3_rmp400(),
# whose data file only Python reads: a Python with mobman installed writes its
# parts (bench/whole_body_model.py) at build time. Empty: they are not built.
set(MOBMAN_BENCH_PYTHON "" CACHE FILEPATH "Python with mobman installed (the whole-body benchmarks' robot), empty: no bench_whole_body*")
set(MOBMAN_WHOLE_BODY_BENCHES bench_whole_body bench_whole_body_dynamics)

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
  if(name IN_LIST MOBMAN_WHOLE_BODY_BENCHES AND NOT MOBMAN_BENCH_PYTHON)
    message(STATUS "${name}: not built (set MOBMAN_BENCH_PYTHON to a Python with mobman installed)")
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE mobman_core benchmark::benchmark)
  target_include_directories(${name} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  # The tests' KDL helpers (kdl_support.hpp): the peers are checked as the tests check them.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/cpp)
  target_compile_definitions(${name} PRIVATE
    MOBMAN_LWA3_URDF="${PROJECT_SOURCE_DIR}/python/mobman/data/lwa3.urdf"
    MOBMAN_BENCH_FLAGS="${MOBMAN_BENCH_FLAGS}")
  # The whole-body benchmarks link the wheel's URDF parser, built with generic
  # flags: a -march=native program crashes on the Model it returns (freeing
  # it), so the native build times mobman alone there.
  if(MOBMAN_PIN_PREFIX AND NOT (name IN_LIST MOBMAN_WHOLE_BODY_BENCHES AND MOBMAN_NATIVE))
    target_include_directories(${name} SYSTEM PRIVATE ${MOBMAN_PIN_PREFIX}/include)
    target_compile_definitions(${name} PRIVATE MOBMAN_HAVE_PINOCCHIO
      BOOST_MPL_LIMIT_LIST_SIZE=30 BOOST_MPL_LIMIT_VECTOR_SIZE=30
      BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS BOOST_FUSION_INVOKE_MAX_ARITY=12)
  endif()
endforeach()

# Not a Google Benchmark: a 1 kHz loop of fixed work, the machine's noise floor.
add_executable(realtime_noise_floor realtime_noise_floor.cpp)

# The whole-body benchmarks: the robot's parts written by Python (rewritten
# when a data file or the script changes), and Pinocchio's URDF parser. The
# parser is the one compiled part of Pinocchio used here
# (libpinocchio_parsers.so of the wheel, configuration time only); the timed
# algorithms stay header-only.
if(MOBMAN_BENCH_PYTHON)
  set(_data ${PROJECT_SOURCE_DIR}/python/mobman/data)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/whole_body_model)
  set(_files arm.urdf dh.toml base.toml whole_body.toml names.txt robot.urdf)
  list(TRANSFORM _files PREPEND ${_out}/)
  add_custom_command(OUTPUT ${_files}
    COMMAND ${MOBMAN_BENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/whole_body_model.py ${_out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/whole_body_model.py ${_data}/lwa3_rmp400.toml ${_data}/lwa3.toml
            ${_data}/rmp400.toml
    COMMENT "the whole-body benchmarks: the parts of MobileManipulator.lwa3_rmp400() (bench/whole_body_model.py)")
  add_custom_target(bench_whole_body_model DEPENDS ${_files})
  foreach(name ${MOBMAN_WHOLE_BODY_BENCHES})
    add_dependencies(${name} bench_whole_body_model)
    target_compile_definitions(${name} PRIVATE MOBMAN_WHOLE_BODY_DIR="${_out}")
    if(MOBMAN_PIN_PREFIX AND NOT MOBMAN_NATIVE)
      target_link_libraries(${name} PRIVATE ${MOBMAN_PIN_PREFIX}/lib/libpinocchio_parsers.so)
      set_target_properties(${name} PROPERTIES BUILD_RPATH ${MOBMAN_PIN_PREFIX}/lib)
    endif()
  endforeach()
endif()
