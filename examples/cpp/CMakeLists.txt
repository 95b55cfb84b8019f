# A consumer of the installed C++ package:
#   cmake -S examples/cpp -B build/example -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build/example
cmake_minimum_required(VERSION 3.18)
project(asmkin_example LANGUAGES CXX)

find_package(asmkin 0.1 CONFIG REQUIRED)

add_executable(asmkin_example main.cpp)
target_link_libraries(asmkin_example PRIVATE asmkin::asmkin)
