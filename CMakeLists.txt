cmake_minimum_required(VERSION 3.20)
project(Meniscus VERSION 0.1.0 LANGUAGES CXX)

# Release with -O3 unless told otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MENISCUS_NATIVE "Compile for the host processor (-march=native)" ON)
# OFF builds a solver without the surface-tension and adhesion sweeps (a case that asks for
# them is refused), to measure what a case without them pays for their presence (issue 8:
# benchmarks/payForWhatYouUse.sh). Not for users.
option(MENISCUS_SURFACE_TENSION "Compile the surface-tension and adhesion forces into the solver" ON)
# The floating-point type of the particle data and the pair arithmetic (src/core/Real.hpp):
# double, or float for half the memory a particle (issue 8; its effect on the tutorials'
# errors: benchmarks/results/singlePrecision.md). Time, reductions and files stay double.
set(MENISCUS_REAL double CACHE STRING "Floating-point type of the particle data: double or float")
set_property(CACHE MENISCUS_REAL PROPERTY STRINGS double float)
if(NOT MENISCUS_REAL STREQUAL "double" AND NOT MENISCUS_REAL STREQUAL "float")
  message(FATAL_ERROR "MENISCUS_REAL is '${MENISCUS_REAL}': valid choices are double and float")
endif()
option(MENISCUS_WERROR "Treat warnings as errors" ON)
option(MENISCUS_TESTS "Build the tests" ON)
option(MENISCUS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (bin/testSanitized, build-sanitize)" OFF)
option(MENISCUS_FUZZ "Build only the libFuzzer targets in fuzz/ (clang; its own build folder, build-fuzz)" OFF)
# The micro-benchmarks need Google Benchmark: on by default only where it is installed, so
# that a machine without it still builds everything else.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  set(benchmarksDefault ON)
else()
  set(benchmarksDefault OFF)
endif()
option(MENISCUS_BENCHMARKS "Build the micro-benchmarks in benchmarks/ (Google Benchmark; not part of ctest)"
       ${benchmarksDefault})

# The micro-benchmarks copy the sweeps in double (benchmarks/micro, compared to 1e-12): not
# converted to Real yet, so a float build leaves them out.
if(MENISCUS_REAL STREQUAL "float" AND MENISCUS_BENCHMARKS)
  message(STATUS "MENISCUS_REAL=float: the micro-benchmarks (benchmarks/micro) are double only; not built")
  set(MENISCUS_BENCHMARKS OFF)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(ZLIB REQUIRED)

add_library(meniscusOptions INTERFACE)
target_compile_options(meniscusOptions INTERFACE -Wall -Wextra)
# GCC 12 at -O3 reports impossible std::string copies (-Wrestrict, GCC bug 105329) and
# Eigen fixed-size loops (-Warray-bounds, -Wstringop-overflow) in correct code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 14)
  target_compile_options(meniscusOptions INTERFACE -Wno-restrict -Wno-array-bounds -Wno-stringop-overflow)
endif()
if(MENISCUS_WERROR)
  target_compile_options(meniscusOptions INTERFACE -Werror)
endif()
if(MENISCUS_NATIVE)
  target_compile_options(meniscusOptions INTERFACE -march=native)
endif()
if(MENISCUS_REAL STREQUAL "float")
  target_compile_definitions(meniscusOptions INTERFACE MENISCUS_REAL_FLOAT)
endif()
if(NOT MENISCUS_SURFACE_TENSION)
  target_compile_definitions(meniscusOptions INTERFACE MENISCUS_NO_SURFACE_FORCES)
endif()
if(MENISCUS_SANITIZE)
  # Every finding stops the program (-fno-sanitize-recover), so that ctest sees it fail.
  set(sanitizeFlags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(meniscusOptions INTERFACE ${sanitizeFlags})
  target_link_options(meniscusOptions INTERFACE ${sanitizeFlags})
  # GCC's -Wmaybe-uninitialized is unreliable under the sanitizers' instrumentation (GCC's
  # documentation says so of -fsanitize=address): it flags libstdc++'s own std::regex.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(meniscusOptions INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
target_include_directories(meniscusOptions INTERFACE ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(meniscusOptions INTERFACE
  MENISCUS_VERSION="${PROJECT_VERSION}"
  MENISCUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(MENISCUS_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(src)
add_subdirectory(applications)
if(MENISCUS_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(MENISCUS_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
