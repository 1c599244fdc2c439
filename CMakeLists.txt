cmake_minimum_required(VERSION 3.25)
project(SamuelStudio VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Learning robot behaviours with SAMUEL's genetic algorithm")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SAMUEL_WITH_QT "Build the Qt parts (GUI, Qt tests); OFF builds and tests the core alone" ON)
option(SAMUEL_WERROR "Treat compiler warnings as errors" OFF)
option(SAMUEL_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SAMUEL_WITH_MPI "samuel sweep across MPI ranks when CMake finds MPI" ON)
set(SAMUEL_SANITIZE "" CACHE STRING
    "Build everything with these sanitizers, e.g. address,undefined or thread (presets asan, tsan)")

if(SAMUEL_SANITIZE)
  # Whole program, so every library the tests reach is instrumented; fail on the first report.
  add_compile_options(-fsanitize=${SAMUEL_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SAMUEL_SANITIZE})
  # Under ASan, Eigen stops trusting malloc's alignment and pads its allocations by hand, while
  # Debian's libpagmo (not instrumented) frees them as plain malloc blocks: "bad-free" inside
  # pagmo::cmaes::evolve. glibc's and ASan's malloc both align to 16 bytes, so keep Eigen's
  # normal setting and the library's ABI.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_library(samuel_warnings INTERFACE)
# GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
target_compile_options(samuel_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> $<$<BOOL:${SAMUEL_WERROR}>:-Werror>)

# Where the shipped resources (profiles, seeds, experiments) live in the source tree;
# installed programs look next to themselves first (see core/resources.cpp).
set(SAMUEL_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")

find_package(box2d REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Pagmo REQUIRED)

if(SAMUEL_WITH_QT)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts WebSockets Svg Test)
  set(CMAKE_AUTOMOC ON)
endif()

if(SAMUEL_FUZZ)
  # Instrument everything the fuzzers reach, so libFuzzer's coverage guidance sees the parser.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()
# Sweeps across ranks (samuel sweep under mpirun or srun) when MPI is here, through its C API;
# without it the same command runs on one machine's threads.
if(SAMUEL_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(STATUS "MPI not found: samuel sweep runs on one machine only")
  endif()
endif()

add_subdirectory(core)
if(SAMUEL_WITH_QT)
  add_subdirectory(simview)
  add_subdirectory(editor)
endif()
add_subdirectory(app)
add_subdirectory(tests)
add_subdirectory(installer)
