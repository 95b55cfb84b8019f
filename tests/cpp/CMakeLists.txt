# The Catch2 suite of the asmkin core: one executable, one CTest test per Catch2 test case.
# Added by the top-level CMakeLists.txt when ASMKIN_BUILD_TESTS=ON. Catch2 v2 (Debian's catch2) or v3.
find_package(Catch2 REQUIRED)

# Every test_<concept>.cpp beside this file, one per header of the core.
file(GLOB ASMKIN_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(asmkin_tests ${ASMKIN_TEST_SOURCES})

if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
  # v3 is a compiled library with its own main.
  target_link_libraries(asmkin_tests PRIVATE asmkin::asmkin Catch2::Catch2WithMain)
  target_compile_definitions(asmkin_tests PRIVATE ASMKIN_CATCH2_V3=1)
else()
  target_sources(asmkin_tests PRIVATE main.cpp)
  target_link_libraries(asmkin_tests PRIVATE asmkin::asmkin Catch2::Catch2)
endif()
target_compile_features(asmkin_tests PRIVATE cxx_std_17)
# test_errors_table.cpp reads docs/errors.md and the public headers from the source tree.
target_compile_definitions(asmkin_tests PRIVATE ASMKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(asmkin_tests PROPERTIES CXX_EXTENSIONS OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(asmkin_tests PRIVATE -Wall -Wextra -Wpedantic)
endif()

include(Catch)
catch_discover_tests(asmkin_tests)

# ASMKIN_NUM_THREADS is read once a process: its cases run in processes of their own.
add_test(NAME threads_env_good COMMAND asmkin_tests "[threads_env_good]")
set_tests_properties(threads_env_good PROPERTIES ENVIRONMENT ASMKIN_NUM_THREADS=3)
add_test(NAME threads_env_bad COMMAND asmkin_tests "[threads_env_bad]")
set_tests_properties(threads_env_bad PROPERTIES ENVIRONMENT ASMKIN_NUM_THREADS=three)

# A consumer that adds asmkin with add_subdirectory configures (without its build type forced), builds and runs.
add_test(NAME cpp_subdirectory_example
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${PROJECT_SOURCE_DIR}/examples/cpp_subdirectory"
          "-DBINARY=${CMAKE_CURRENT_BINARY_DIR}/cpp_subdirectory" "-DGENERATOR=${CMAKE_GENERATOR}"
          "-DCXX=${CMAKE_CXX_COMPILER}" "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}" "-DEIGEN_DIR=${Eigen3_DIR}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/subdirectory_example.cmake")

# Without Eigen, configuring stops with the advice of README.md (what to install, or CMAKE_PREFIX_PATH).
add_test(NAME cmake_without_eigen_says_what_to_install
  COMMAND "${CMAKE_COMMAND}" -S "${PROJECT_SOURCE_DIR}" -B "${CMAKE_CURRENT_BINARY_DIR}/without_eigen"
          -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON)
set_tests_properties(cmake_without_eigen_says_what_to_install PROPERTIES
  PASS_REGULAR_EXPRESSION "found none.*libeigen3-dev.*cmeel-eigen.*CMAKE_PREFIX_PATH")
