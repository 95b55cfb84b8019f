# libFuzzer targets (docs/reliability.md; scripts/fuzz.sh builds and runs them). Added by the top-level
# CMakeLists.txt when ASMKIN_BUILD_FUZZERS=ON, which also builds the library with ASan + UBSan and
# libFuzzer's coverage instrumentation. Clang only: libFuzzer ships with it (Debian: libclang-rt-14-dev).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ASMKIN_BUILD_FUZZERS needs Clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
endif()

foreach(target fuzz_mechanism fuzz_vector_trig)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE asmkin::asmkin)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer -Wall -Wextra -Wpedantic)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
endforeach()
