cmake_minimum_required(VERSION 3.20)
project(mobman VERSION 0.1.0 LANGUAGES CXX)

# Build pieces: the C++ library is always built; the Python extension when
# scikit-build-core drives the build (pip install .); tests and benchmarks on
# request (make test builds them in build/).
if(DEFINED SKBUILD)
  set(MOBMAN_PYTHON_DEFAULT ON)
else()
  set(MOBMAN_PYTHON_DEFAULT OFF)
endif()
option(MOBMAN_BUILD_PYTHON "Build the Python extension mobman._core" ${MOBMAN_PYTHON_DEFAULT})
option(MOBMAN_BUILD_TESTS "Build the GoogleTest suite (ctest)" OFF)
option(MOBMAN_BUILD_BENCH "Build the Google Benchmark programs" OFF)
# Opt-in for local benchmarks only: the wheel stays portable. Eigen's maximum
# alignment is pinned to 16 bytes so that Eigen objects keep the same layout
# and allocator as in Debian's generically built KDL (docs/design.md, "Build").
option(MOBMAN_NATIVE "Compile with -march=native (local benchmarks only)" OFF)

# make sanitize: the C++ tests under AddressSanitizer and
# UndefinedBehaviorSanitizer, in a build of their own (build/sanitize). Every
# target is instrumented (a static library and the tests, so the checks see
# both sides of each call); -fno-sanitize-recover makes any undefined
# behaviour fatal, so a finding fails ctest. -O2 keeps the instrumented suite
# fast (measured: the whole suite 4.3 min CPU at -O2, the closed-loop tests
# alone ~5 min each at -O1); the Makefile picks the Debug build type, so that
# assertions (Eigen's index checks among them) stay on. Eigen decides from
# __SANITIZE_ADDRESS__ that malloc is not 16-byte aligned and switches to its
# own aligned allocator, while Debian's KDL (an oracle of the tests) was built
# with glibc's: memory allocated on one side and freed on the other was a
# bad free (four KDL tests). glibc's and ASan's malloc are both 16-byte aligned
# on 64-bit Linux (Eigen asserts it in Debug), so every side uses malloc.
# -g1 (after Debug's -g, so it wins): line tables for the reports' stack
# traces, no variable info, which costs make test's build a quarter of its
# time (one controller: 14.2 s at -g, 10.3 s at -g1).
option(MOBMAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MOBMAN_SANITIZE)
  set(MOBMAN_SANITIZERS -fsanitize=address,undefined)
  add_compile_options(${MOBMAN_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer -O2 -g1)
  add_compile_definitions(MOBMAN_SANITIZE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(${MOBMAN_SANITIZERS})
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
# ProxSuite's dense ProxQP, the solver of the whole-body QP resolver
# (control/whole_body/qp_resolution.hpp): header-only, from the proxsuite
# wheel (pyproject.toml's build requirements) whose cmeel.prefix holds its
# headers and CMake files, as the pin wheel does for Pinocchio. Looked up
# there through the Python interpreter that has the wheel when it is not on
# CMAKE_PREFIX_PATH already. Only the scalar component: the vectorized ones
# need simde.
find_package(proxsuite 0.6 CONFIG QUIET COMPONENTS proxsuite)
if(NOT proxsuite_FOUND)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c
      "import importlib.util, pathlib; print(pathlib.Path(importlib.util.find_spec('proxsuite').origin).parents[4])"
    OUTPUT_VARIABLE MOBMAN_PROXSUITE_PREFIX OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _mobman_proxsuite_rc)
  if(NOT _mobman_proxsuite_rc EQUAL 0)
    message(FATAL_ERROR "ProxSuite not found: pip install proxsuite into ${Python_EXECUTABLE}'s environment "
                        "(make does), or pass its cmeel.prefix in CMAKE_PREFIX_PATH")
  endif()
  find_package(proxsuite 0.6 CONFIG REQUIRED COMPONENTS proxsuite PATHS ${MOBMAN_PROXSUITE_PREFIX} NO_DEFAULT_PATH)
endif()

include(GNUInstallDirs)

# ---------------------------------------------------------------- core library
file(GLOB_RECURSE MOBMAN_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpp/src/*.cpp)
add_library(mobman_core STATIC ${MOBMAN_SOURCES})
add_library(mobman::core ALIAS mobman_core)
set_target_properties(mobman_core PROPERTIES EXPORT_NAME core OUTPUT_NAME mobman)
target_include_directories(mobman_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(mobman_core SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
# Public: Eigen and KDL (mobman/io/kdl_chain.hpp includes <kdl/chain.hpp>).
# Private: urdfdom (only cpp/src/io/urdf.cpp includes it); the library is
# static, so its imported target still reaches consumers' link lines.
target_link_libraries(mobman_core PUBLIC Eigen3::Eigen ${orocos_kdl_LIBRARIES} PRIVATE urdfdom::urdfdom_model)
# ProxSuite is header-only and only cpp/src/control/whole_body/qp_resolution.cpp
# includes it: its headers, not its target, so that the installed package's
# consumers need no ProxSuite (mobman's headers do not include it).
target_include_directories(mobman_core SYSTEM PRIVATE
  $<TARGET_PROPERTY:proxsuite::proxsuite,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_features(mobman_core PUBLIC cxx_std_17)
target_compile_options(mobman_core PRIVATE -Wall -Wextra)
# Eigen's ABI across the library boundary: the alignment (and so the layout
# of the structs holding them) of fixed-size Eigen objects such as Vector4d or
# Matrix<double, 6, 6>, and how Eigen allocates and frees dynamic-size ones,
# follow EIGEN_MAX_ALIGN_BYTES, whose default grows with the instruction set
# (16 for SSE2/NEON, 32 with AVX, 64 with AVX-512). The library and every
# program that passes Eigen objects to it must agree, so the value is pinned
# PUBLIC (exported with mobman::core): a consumer compiled with -mavx2 or
# -march=native keeps the ABI of the portable library. 16 is the default of
# the generic x86-64 build, so the library's own code is unchanged by it, and
# Debian's generically built KDL has it too.
set(MOBMAN_EIGEN_MAX_ALIGN_BYTES 16)
target_compile_definitions(mobman_core PUBLIC EIGEN_MAX_ALIGN_BYTES=${MOBMAN_EIGEN_MAX_ALIGN_BYTES})
if(MOBMAN_NATIVE)
  target_compile_options(mobman_core PUBLIC -march=native)
endif()

# ------------------------------------------------------------ Python extension
if(MOBMAN_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB MOBMAN_BINDINGS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/bindings/*.cpp)
  pybind11_add_module(_core ${MOBMAN_BINDINGS})
  target_link_libraries(_core PRIVATE mobman_core)
  # pip install: the install prefix is the wheel's data tree (pyproject.toml,
  # wheel.install-dir), so the extension goes into the package explicitly.
  if(SKBUILD)
    set(MOBMAN_PACKAGE_DIR ${SKBUILD_PLATLIB_DIR}/mobman)
  else()
    set(MOBMAN_PACKAGE_DIR mobman)
  endif()
  install(TARGETS _core DESTINATION ${MOBMAN_PACKAGE_DIR})
  # The type stubs of mobman._core (mobman/_core/*.pyi beside the extension),
  # written by pybind11-stubgen from the module just built, so that they are
  # always those of the bindings: the module is imported from a staging
  # package of its own (nothing of python/mobman is needed).
  option(MOBMAN_STUBS "Write the type stubs of mobman._core (needs pybind11-stubgen)" ON)
  if(MOBMAN_STUBS)
    set(MOBMAN_STUB_STAGE ${PROJECT_BINARY_DIR}/stub-stage)
    # The build's own PYTHONPATH is kept: pip's isolated build environment,
    # where pybind11-stubgen is installed, reaches the interpreter through it.
    set(MOBMAN_STUB_PYTHONPATH ${MOBMAN_STUB_STAGE})
    if(DEFINED ENV{PYTHONPATH})
      string(APPEND MOBMAN_STUB_PYTHONPATH ":$ENV{PYTHONPATH}")
    endif()
    add_custom_command(TARGET _core POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E rm -rf ${MOBMAN_STUB_STAGE} ${PROJECT_BINARY_DIR}/stubs
      COMMAND ${CMAKE_COMMAND} -E make_directory ${MOBMAN_STUB_STAGE}/mobman
      COMMAND ${CMAKE_COMMAND} -E touch ${MOBMAN_STUB_STAGE}/mobman/__init__.py
      COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:_core> ${MOBMAN_STUB_STAGE}/mobman/
      COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${MOBMAN_STUB_PYTHONPATH}
              ${Python_EXECUTABLE} -m pybind11_stubgen --exit-code mobman._core -o ${PROJECT_BINARY_DIR}/stubs
      COMMENT "Type stubs of mobman._core"
      VERBATIM)
    install(DIRECTORY ${PROJECT_BINARY_DIR}/stubs/mobman/_core DESTINATION ${MOBMAN_PACKAGE_DIR})
  endif()
endif()

# ------------------------------------------------ install: mobman::core package
# Relative destinations only, so that the exported targets are relocatable:
# mobmanTargets.cmake computes its prefix from its own location, and the
# package works wherever its files land with the same layout. pip install
# sets the install prefix to the wheel's data tree (pyproject.toml:
# wheel.install-dir), which pip unpacks into the environment's prefix
# (.venv/include/mobman, .venv/lib/cmake/mobman, .venv/share/mobman, ...);
# cmake --install --prefix DIR puts the same tree under DIR.
set(MOBMAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mobman)
install(TARGETS mobman_core EXPORT mobmanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY cpp/include/mobman DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES python/mobman/data/lwa3.urdf python/mobman/data/rmp400.toml DESTINATION ${CMAKE_INSTALL_DATADIR}/mobman)
install(EXPORT mobmanTargets NAMESPACE mobman:: DESTINATION ${MOBMAN_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/mobmanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mobmanConfig.cmake INSTALL_DESTINATION ${MOBMAN_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mobmanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mobmanConfig.cmake ${PROJECT_BINARY_DIR}/mobmanConfigVersion.cmake
  DESTINATION ${MOBMAN_CMAKE_DIR})

# ------------------------------------------------------------------ tests/bench
if(MOBMAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
if(MOBMAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
