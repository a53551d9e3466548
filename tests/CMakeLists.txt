find_package(GTest REQUIRED)
include(GoogleTest)

# granvdw_test(name SOURCES a.cpp ... LIBS lib ...): one GoogleTest binary,
# its tests registered with CTest one by one.
function(granvdw_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    GRANVDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRANVDW_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

find_program(PYTHON3_DEBIAN NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
# What every Python test finds in its environment: the executables under test
# and the trees.
set(PY_TEST_ENV "GRANVDW_SIM=$<TARGET_FILE:granvdw-sim>;GRANVDW_ANALYZE=$<TARGET_FILE:granvdw-analyze>;\
GRANVDW_SOURCE_DIR=${PROJECT_SOURCE_DIR};GRANVDW_BINARY_DIR=${PROJECT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(analysis)
add_subdirectory(cli)
add_subdirectory(sweep)
add_subdirectory(ecosystem)
add_subdirectory(python)
add_subdirectory(validation)

# flake8 over the tree's Python (.flake8); scripts/lint, which CI runs, adds
# the C++ checks.
add_test(NAME lint_python COMMAND ${PROJECT_SOURCE_DIR}/scripts/lint --python
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(lint_python PROPERTIES SKIP_RETURN_CODE 77)
