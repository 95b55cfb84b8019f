cmake_minimum_required(VERSION 3.18)
# The one place the version is set: pyproject.toml reads it from here, version.hpp is generated from it.
project(asmkin VERSION 0.1.0 DESCRIPTION "Kinematics of a 4-DOF articulated steering mechanism" LANGUAGES CXX)

include(GNUInstallDirs)

# Built on its own, asmkin defaults to Release; added to another project (add_subdirectory, FetchContent) it
# leaves the build type to that project. PROJECT_IS_TOP_LEVEL comes with CMake 3.21; this is its test.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ASMKIN_IS_TOP_LEVEL ON)
else()
  set(ASMKIN_IS_TOP_LEVEL OFF)
endif()
if(ASMKIN_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The Python module is built when scikit-build-core drives the build or when asked for.
if(SKBUILD)
  set(ASMKIN_PYTHON_DEFAULT ON)
else()
  set(ASMKIN_PYTHON_DEFAULT OFF)
endif()
option(ASMKIN_BUILD_PYTHON "Build the Python module asmkin._core" ${ASMKIN_PYTHON_DEFAULT})
option(ASMKIN_BUILD_TESTS "Build the Catch2 test suite (Catch2 v2 or v3)" OFF)
option(ASMKIN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(ASMKIN_SANITIZE "Build the library and the Catch2 suite with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ASMKIN_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (Clang only; sanitizers included)" OFF)

# Eigen 3.4: a system installation first; a pip build without one gets it from the cmeel-eigen build
# requirement, whose CMake package sits under <site-packages>/cmeel.prefix.
find_package(Eigen3 3.4 CONFIG QUIET)
if(NOT Eigen3_FOUND)
  find_package(Python COMPONENTS Interpreter QUIET)
  if(Python_Interpreter_FOUND)
    execute_process(
      COMMAND "${Python_EXECUTABLE}" -c
              "import os, sys; print(';'.join(os.path.join(p, 'cmeel.prefix') for p in sys.path if os.path.isdir(os.path.join(p, 'cmeel.prefix'))))"
      OUTPUT_VARIABLE ASMKIN_CMEEL_PREFIXES OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  find_package(Eigen3 3.4 CONFIG QUIET HINTS ${ASMKIN_CMEEL_PREFIXES})
endif()
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "asmkin needs Eigen 3.4 or newer (its CMake package, Eigen3Config.cmake) and found none.\n"
    "Install one (README.md, section C++):\n"
    "  Debian, Ubuntu: sudo apt-get install libeigen3-dev\n"
    "  macOS: brew install eigen\n"
    "  pip: python -m pip install cmeel-eigen, in the Python that CMake finds (asmkin then looks in its "
    "<site-packages>/cmeel.prefix itself), or pass -DCMAKE_PREFIX_PATH=<site-packages>/cmeel.prefix\n"
    "or pass -DCMAKE_PREFIX_PATH=<prefix> (or -DEigen3_DIR=<dir of Eigen3Config.cmake>) for another installation.")
endif()
message(STATUS "asmkin: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")

configure_file(cpp/version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/include/asmkin/version.hpp" @ONLY)

add_library(asmkin
  cpp/src/transforms.cpp
  cpp/src/chain.cpp
  cpp/src/cylinder_linkage.cpp
  cpp/src/cylinder_spec.cpp
  cpp/src/steer_linkage.cpp
  cpp/src/rear_pitch_linkage.cpp
  cpp/src/front_pitch_linkage.cpp
  cpp/src/joint_range.cpp
  cpp/src/mechanism.cpp
  cpp/src/batch.cpp
  cpp/src/jacobian.cpp
  cpp/src/vector_trig.cpp
  cpp/src/paper.cpp
  cpp/src/workspace.cpp
  cpp/src/articulation.cpp
  cpp/src/transmission.cpp
  cpp/src/inverse_kinematics.cpp
  cpp/src/orientation_family.cpp
  cpp/src/position_family.cpp
  cpp/src/vehicle.cpp
  cpp/src/tolerance.cpp
  cpp/src/parallel.cpp
  cpp/src/vocabulary.cpp
  cpp/src/pins.cpp
  cpp/src/robot_description.cpp)
add_library(asmkin::asmkin ALIAS asmkin)
target_include_directories(asmkin PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(asmkin PUBLIC Eigen3::Eigen)
# The thread pool (parallel.cpp) runs on std::thread. A plain flag, not Threads::Threads, so that the
# exported static target needs nothing more from its consumers.
find_package(Threads REQUIRED)
target_link_libraries(asmkin PRIVATE ${CMAKE_THREAD_LIBS_INIT})
# The batch kernels are compiled for several instruction sets in one file; without contraction into FMA
# every build evaluates the same expressions, so results do not depend on the block or the CPU path.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(cpp/src/batch.cpp cpp/src/jacobian.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
target_compile_features(asmkin PUBLIC cxx_std_17)
set_target_properties(asmkin PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_EXTENSIONS OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(asmkin PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${ASMKIN_WARNINGS_AS_ERRORS}>:-Werror>)
endif()
# ASan + UBSan (scripts/sanitize.sh, docs/reliability.md): every report aborts, none is recovered from.
# PUBLIC so that the tests and fuzzers linking asmkin get the same runtime; BUILD_INTERFACE keeps the flags
# out of the installed package. The fuzzers also instrument the library for libFuzzer's coverage.
if(ASMKIN_SANITIZE OR ASMKIN_BUILD_FUZZERS)
  # float-cast-overflow (a NaN or out-of-range double converted to an integer) is in Clang's "undefined"
  # group but not in GCC's.
  set(ASMKIN_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  target_compile_options(asmkin PUBLIC "$<BUILD_INTERFACE:${ASMKIN_SANITIZER_FLAGS}>"
    PRIVATE $<$<BOOL:${ASMKIN_BUILD_FUZZERS}>:-fsanitize=fuzzer-no-link>)
  target_link_options(asmkin PUBLIC "$<BUILD_INTERFACE:${ASMKIN_SANITIZER_FLAGS}>")
endif()

if(ASMKIN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(ASMKIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

if(ASMKIN_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# The C++ package: headers, library and asmkinConfig.cmake for find_package(asmkin CONFIG).
# A wheel carries only the Python module.
if(NOT SKBUILD)
  include(CMakePackageConfigHelpers)
  install(TARGETS asmkin EXPORT asmkinTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY cpp/include/asmkin DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/include/asmkin/version.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/asmkin)
  set(ASMKIN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/asmkin)
  install(EXPORT asmkinTargets NAMESPACE asmkin:: DESTINATION ${ASMKIN_CMAKE_DIR})
  configure_package_config_file(cmake/asmkinConfig.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/asmkinConfig.cmake"
    INSTALL_DESTINATION ${ASMKIN_CMAKE_DIR})
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/asmkinConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/asmkinConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/asmkinConfigVersion.cmake"
    DESTINATION ${ASMKIN_CMAKE_DIR})
endif()
