cmake_minimum_required(VERSION 3.25)
project(ooe VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OOE_WERROR "Treat warnings as errors (on in CI)" OFF)
option(OOE_BUILD_TESTS "Build the tests" ON)
option(OOE_BUILD_BENCH "Build the benchmarks" ON)
option(OOE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OOE_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; implies OOE_SANITIZE)" OFF)
option(OOE_UNITY_TESTS "Compile each module's tests as one translation unit" ON)
option(OOE_UNITY_SOURCES "Compile the ooe command and some libraries as one translation unit each" ON)
option(OOE_BUILD_PYTHON "Build the Python package ooe (python/: pybind11, numpy)" ON)

add_compile_options(-Wall -Wextra)
if(OOE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OOE_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
  endif()
  set(OOE_SANITIZE ON)
  # Coverage feedback for libFuzzer in every library; the harnesses link the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(OOE_SANITIZE)
  set(OOE_SANITIZERS "address,undefined")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # Out-of-range float-to-int conversions are UB that GCC's UBSan does not check.
    string(APPEND OOE_SANITIZERS ",float-cast-overflow")
  endif()
  # -g1: line tables for the reports (the sanitizer build is a stage of scripts/test and of CI).
  # -O2: the same tests ran 1.45x faster than at -O1 under clang's sanitizers (placement and
  # scenario checks, 17.5 -> 12.0 s and 13.9 -> 9.7 s), for a somewhat longer build.
  set(OOE_SANITIZE_OPT "-O2" CACHE STRING "Optimisation level of the sanitizer build")
  add_compile_options(-fsanitize=${OOE_SANITIZERS} -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer ${OOE_SANITIZE_OPT} -g1)
  add_link_options(-fsanitize=${OOE_SANITIZERS})
endif()
if(OOE_WERROR)
  add_compile_options(-Werror)
endif()

# Our RelWithDebInfo-like Release: optimised, asserts on (they guard against bugs, not input).
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

include(cmake/OoeVersion.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs dnn objdetect videoio)
find_package(Bullet REQUIRED)
find_package(assimp REQUIRED)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(octomap REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# SDF (Gazebo) world files: XML, read with tinyxml2 (scenarios/sdf_world.cc).
find_package(tinyxml2 REQUIRED)

# The Python package: Debian's pybind11 and numpy belong to Debian's python3, which a PATH with
# pyenv or a venv first can hide, so /usr/bin/python3 is preferred unless Python_EXECUTABLE is
# given. Off in sanitizer builds (an instrumented extension needs the runtime preloaded into the
# interpreter). Its static libraries are linked into a shared module: position-independent code,
# without semantic interposition (which would keep GCC from inlining across our own functions).
if(OOE_BUILD_PYTHON AND OOE_SANITIZE)
  message(STATUS "OOE_BUILD_PYTHON off: not with OOE_SANITIZE / OOE_FUZZ")
  set(OOE_BUILD_PYTHON OFF)
endif()
if(OOE_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

if(OOE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# ooe_add_tests(<module> <target-to-link> <sources...>): one gtest binary per module, test names
# prefixed "<module>." so `ctest -R '^mapping'` runs one module's tests. With OOE_UNITY_TESTS (the
# default) a module's test files compile as one unity translation unit: each file alone spent most
# of its time in the front end (gtest, Eigen and our headers parsed and instantiated again), and
# the test files were 45 % of the build's CPU time. A test file whose helpers share a name with
# another file's keeps them in a namespace named after the file. -DOOE_UNITY_TESTS=OFF compiles
# one object per file (quicker rebuilds while editing one test).
function(ooe_add_tests module lib)
  if(NOT OOE_BUILD_TESTS)
    return()
  endif()
  set(target ooe_${module}_tests)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE ${lib} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE OOE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               OOE_SANITIZED=$<BOOL:${OOE_SANITIZE}>)
  if(OOE_UNITY_TESTS)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  gtest_discover_tests(${target} TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

# Sources include each other as "ooe/<module>/<file>.h", as an installed tree has them
# (<prefix>/include/ooe/<module>/): in the build tree include/ooe is a link to the source root.
# The namespace keeps our common/ and config.h from shadowing a user's own.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include)
file(CREATE_LINK ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/include/ooe SYMBOLIC)

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(worlds)
add_subdirectory(detection)
add_subdirectory(mapping)
add_subdirectory(planners)
add_subdirectory(scenarios)
add_subdirectory(analysis)
add_subdirectory(runner)
# With OOE_UNITY_SOURCES (the default) these libraries compile as one translation unit each, as
# the tests and the ooe command do: most of each file's time went to parsing the same headers
# (Release, one core of the 2-core VM, separate -> one: analysis 102 -> 39 CPU s, detection 62 ->
# 20, runner 155 -> 57, sim 87 -> 66; common gained nothing). Only libraries whose files share no
# name outside a class are merged (worlds, planners and scenarios repeat small helpers; mapping
# compiles projective.cc at -O3). -DOOE_UNITY_SOURCES=OFF: one object per file (quicker rebuilds
# while editing one).
if(OOE_UNITY_SOURCES)
  foreach(_m sim detection analysis runner)
    set_target_properties(ooe_${_m} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    # GCC warns when a class defined in an included file has a member of an anonymous namespace's
    # type, as it would be a linkage error in a header; a .cc file merged here is no header.
    target_compile_options(ooe_${_m} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  endforeach()
  # Files that alone need a heavy shared library (video, cairo) stay objects of their own: merged,
  # every program linking the library would load them (bench_trial: 62 -> 274 shared libraries,
  # peak RSS 146 -> 198 MiB).
  set_source_files_properties(${PROJECT_SOURCE_DIR}/runner/replay.cc TARGET_DIRECTORY ooe_runner
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/analysis/figures.cc TARGET_DIRECTORY
                              ooe_analysis PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
if(OOE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(OOE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)

# Install rules, the ooe CMake package (find_package(ooe)) and its test install.cmake_export.
include(cmake/OoeInstall.cmake)
