cmake_minimum_required(VERSION 3.20)
project(granvdw VERSION 0.2.0 LANGUAGES C CXX)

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
find_package(ZLIB REQUIRED)  # gzip-compressed LAMMPS dumps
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
add_subdirectory(python)  # the granvdw Python module, when pybind11 is found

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

# The validation records (checkpoints, series) and the scripts that need a
# source tree (building, testing, linting, benchmarking) stay out of the
# installed tree; the docs go in, where --help and the man pages point.
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granvdw PATTERN "validation" EXCLUDE)
install(DIRECTORY scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granvdw/scripts USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE PATTERN "demo" EXCLUDE PATTERN "test" EXCLUDE PATTERN "lint" EXCLUDE
        PATTERN "lint-baseline.txt" EXCLUDE PATTERN "bench-sim" EXCLUDE PATTERN "install-deps" EXCLUDE)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md LICENSE CHANGELOG.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY workflow/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granvdw/workflow USE_SOURCE_PERMISSIONS
        PATTERN "__pycache__" EXCLUDE)

# The installed tree works on its own (README, "Installed use"): programs in
# PREFIX/bin, which share/granvdw/scripts/sweep and workflow/Snakefile find
# there; man pages made by help2man from each program's --help (when
# help2man is found); bash completion.
install(FILES completion/granvdw.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME granvdw-sim)
install(FILES completion/granvdw.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME granvdw-analyze)
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(man_pages "")
  foreach(tool IN ITEMS granvdw-sim granvdw-analyze)
    set(page ${PROJECT_BINARY_DIR}/man/${tool}.1)
    if(tool STREQUAL granvdw-sim)
      set(what "soft-sphere MD of a vibrated granular gas with van der Waals cohesion")
    else()
      set(what "structure and phase observables of a granular trajectory (H5MD)")
    endif()
    # granvdw-analyze's subcommands each get their options in the page.
    set(include ${PROJECT_BINARY_DIR}/man/${tool}.h2m)
    set(subcommands "")
    if(tool STREQUAL granvdw-analyze)
      set(subcommands particles observables xyz xdmf classify table predict)
    endif()
    add_custom_command(OUTPUT ${page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
      COMMAND ${PROJECT_SOURCE_DIR}/cmake/man_subcommands.sh $<TARGET_FILE:${tool}> ${include} ${subcommands}
      COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1 --source=granvdw "--name=${what}"
              --version-string=${PROJECT_VERSION} --include=${include} --output=${page} $<TARGET_FILE:${tool}>
      DEPENDS ${tool} ${PROJECT_SOURCE_DIR}/cmake/man_subcommands.sh
      COMMENT "help2man ${tool}"
      VERBATIM)
    list(APPEND man_pages ${page})
  endforeach()
  add_custom_target(man ALL DEPENDS ${man_pages})
  install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 OPTIONAL)
else()
  message(STATUS "help2man not found: no man pages (scripts/install-deps installs it)")
endif()
