find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.12 CONFIG REQUIRED)

pybind11_add_module(_core MODULE
  src/module.cpp
  src/bind_geometry.cpp
  src/bind_mechanism.cpp
  src/bind_paper.cpp
  src/bind_workspace.cpp
  src/bind_modes.cpp
  src/bind_kinematics.cpp
  src/bind_design.cpp
  src/bind_threads.cpp
  src/bind_description.cpp
  src/arrays.cpp
  src/keywords.cpp
  src/progress.cpp
  src/results.cpp
  src/values.cpp)
target_link_libraries(_core PRIVATE asmkin::asmkin)
target_compile_definitions(_core PRIVATE ASMKIN_VERSION_INFO="${PROJECT_VERSION}")
install(TARGETS _core LIBRARY DESTINATION asmkin)
