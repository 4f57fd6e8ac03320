cmake_minimum_required(VERSION 3.22)
project(tracelab VERSION 0.1.0 LANGUAGES CXX)

# All build-time settings in one place.
# x86-64-v3 = AVX2 + FMA: what the SIMD paths are written for (they have no
# scalar fallback, so the build requires it: see the check below), and
# (unlike -march=native on an AVX-512 machine) what valgrind can still run.
set(TRACELAB_ARCH "x86-64-v3" CACHE STRING
  "Target for -march, with AVX2 and FMA: x86-64-v3 or newer ('' for the compiler's default)")
option(TRACELAB_TESTS "Build the GoogleTest suite" ON)
option(TRACELAB_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(TRACELAB_APP "Build the tracelab command-line program" ON)
option(TRACELAB_TBB "Build the tbb scheduler when oneTBB is found" ON)
option(TRACELAB_EMBREE "Build the embree structure when Embree 3 is found" ON)
option(TRACELAB_MPI "Distribute render and bench --sweep over MPI when MPI is found" ON)
set(TRACELAB_SANITIZE "" CACHE STRING "Sanitizers for every target: '', 'address,undefined' or 'thread'")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Determinism: every stage must give a bitwise-identical image, so the compiler
# must never fuse a*b+c into one FMA in one code path and not in another.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# GCC 12 warns about std::string's own memcpy at -O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(TRACELAB_ARCH)
  add_compile_options(-march=${TRACELAB_ARCH})
endif()
# AVX2 and FMA are required (tracer/geometry/avx2.h): say so here, once, rather
# than with a compile error in every SIMD file or an illegal instruction at run
# time. First the target: does the compiler define both for TRACELAB_ARCH?
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "")
if(TRACELAB_ARCH)
  set(CMAKE_REQUIRED_FLAGS "-march=${TRACELAB_ARCH}")
endif()
string(MAKE_C_IDENTIFIER "TRACELAB_AVX2_FMA_${TRACELAB_ARCH}" _tracelab_arch_check)
check_cxx_source_compiles("
#if !defined(__AVX2__) || !defined(__FMA__)
#error no AVX2 or no FMA
#endif
int main() { return 0; }" ${_tracelab_arch_check})
unset(CMAKE_REQUIRED_FLAGS)
if(NOT ${_tracelab_arch_check})
  if(TRACELAB_ARCH)
    set(_tracelab_target "-march=${TRACELAB_ARCH}")
  else()
    set(_tracelab_target "the compiler's default target")
  endif()
  message(FATAL_ERROR "tracelab needs AVX2 and FMA, which ${_tracelab_target} does not give: "
    "set TRACELAB_ARCH to x86-64-v3 (the default) or a newer target.")
endif()
# Then the machine that builds (and runs the tests, whose discovery runs them):
# its CPU must run what the target allows.
if(NOT CMAKE_CROSSCOMPILING AND EXISTS /proc/cpuinfo)
  file(STRINGS /proc/cpuinfo _tracelab_cpu_flags REGEX "^flags" LIMIT_COUNT 1)
  if(NOT _tracelab_cpu_flags MATCHES "[ \t]avx2([ \t]|$)" OR
     NOT _tracelab_cpu_flags MATCHES "[ \t]fma([ \t]|$)")
    message(FATAL_ERROR "tracelab needs a CPU with AVX2 and FMA (x86-64-v3: Intel Haswell, "
      "AMD Excavator or newer), and /proc/cpuinfo shows no avx2 or no fma on this one. The SIMD "
      "paths have no scalar fallback: build and run tracelab on an x86-64-v3 machine.")
  endif()
endif()
if(TRACELAB_SANITIZE)
  add_compile_options(-fsanitize=${TRACELAB_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TRACELAB_SANITIZE})
endif()

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)  # glTF and PLY scenes (tracer/scene)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(OpenEXR 3 CONFIG REQUIRED)  # EXR images (libopenexr-dev)

add_subdirectory(tracer)
if(TRACELAB_APP)
  find_package(CLI11 REQUIRED)
  add_subdirectory(app)
endif()
if(TRACELAB_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TRACELAB_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
