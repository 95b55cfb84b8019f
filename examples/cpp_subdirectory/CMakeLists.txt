# A consumer that builds asmkin as part of its own project (add_subdirectory; FetchContent is the same):
#   cmake -S examples/cpp_subdirectory -B build/subdirectory && cmake --build build/subdirectory
# It runs the program of examples/cpp. ctest runs it (tests/cpp/subdirectory_example.cmake).
cmake_minimum_required(VERSION 3.18)
project(asmkin_subdirectory_example LANGUAGES CXX)

set(build_type_before "${CMAKE_BUILD_TYPE}")
add_subdirectory(../.. asmkin)
# A project added below another leaves the build type to the project above.
if(NOT "${CMAKE_BUILD_TYPE}" STREQUAL "${build_type_before}")
  message(FATAL_ERROR "asmkin changed CMAKE_BUILD_TYPE from '${build_type_before}' to '${CMAKE_BUILD_TYPE}'")
endif()

add_executable(asmkin_subdirectory_example ../cpp/main.cpp)
target_link_libraries(asmkin_subdirectory_example PRIVATE asmkin::asmkin)
