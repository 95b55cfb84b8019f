# cmake -DSOURCE=<examples/cpp_subdirectory> -DBINARY=<build dir> -DGENERATOR=... -DCXX=... [-DLAUNCHER=...]
# [-DEIGEN_DIR=...] -P subdirectory_example.cmake: configures, builds (2 jobs) and runs the example that adds
# asmkin with add_subdirectory; any failing step fails the test.
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${ARGV}")
  endif()
endfunction()

file(REMOVE_RECURSE "${BINARY}")
set(options -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX}")
if(LAUNCHER)
  list(APPEND options "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
if(EIGEN_DIR)
  list(APPEND options "-DEigen3_DIR=${EIGEN_DIR}")
endif()
run("${CMAKE_COMMAND}" -S "${SOURCE}" -B "${BINARY}" ${options})
run("${CMAKE_COMMAND}" --build "${BINARY}" --parallel 2)
run("${BINARY}/asmkin_subdirectory_example")
