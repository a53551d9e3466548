cmake_minimum_required(VERSION 3.20)
project(granvdw VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Portable by default (x86-64-v2 runs on every x86 machine of the last decade);
# GRANVDW_NATIVE tunes for the build host, for runs that stay on it.
option(GRANVDW_NATIVE "Optimise for the build machine (-march=native)" OFF)
option(GRANVDW_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(GRANVDW_TESTS "Build the test suite" ON)
option(GRANVDW_BENCH "Build Google Benchmark kernels" ON)
# libFuzzer targets of tests/fuzz (clang only; tests/fuzz/run.sh): builds
# common/ and the fuzzers, nothing else.
option(GRANVDW_FUZZ "Build only the libFuzzer targets (CC=clang CXX=clang++)" OFF)

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(GRANVDW_NATIVE)
  add_compile_options(-march=native)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options(-march=x86-64-v2 -mtune=generic)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# Results must not depend on contraction choices of the compiler: FMA use would
# differ between -march levels, so the trajectory of a seed would too.
add_compile_options(-ffp-contract=off)

if(GRANVDW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GSL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(CGAL REQUIRED)

if(GRANVDW_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(common)
  add_subdirectory(tests/fuzz)
  return()
endif()

include(GNUInstallDirs)
set(GRANVDW_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/granvdw")

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(analysis)

if(GRANVDW_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRANVDW_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granvdw)
install(DIRECTORY scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granvdw/scripts USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY workflow/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granvdw/workflow USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE)
