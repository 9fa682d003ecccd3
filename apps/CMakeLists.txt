# The `spindle` command-line tool (target spindle_cli).

# Debian's CLI11 package ships a CMake config with CLI11::CLI11; other installs may only have the
# header, and without CLI11 the library still builds, just without the tool.
if(TARGET CLI11::CLI11)
  set(SPINDLE_CLI11 CLI11::CLI11)
else()
  find_path(SPINDLE_CLI11_INCLUDE_DIR CLI/CLI.hpp)
  if(NOT SPINDLE_CLI11_INCLUDE_DIR)
    message(STATUS "CLI11 not found: the spindle command-line tool is not built")
    return()
  endif()
  add_library(spindle_cli11 INTERFACE)
  target_include_directories(spindle_cli11 SYSTEM INTERFACE ${SPINDLE_CLI11_INCLUDE_DIR})
  set(SPINDLE_CLI11 spindle_cli11)
endif()

# Code that depends on neither spindle nor CLI11, so that tests and fuzzers can link it alone.
add_library(spindle_cli_util STATIC
  vector_parse.cpp
  json_writer.cpp
  text_table.cpp
  csv_table.cpp
)
target_include_directories(spindle_cli_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(spindle_cli
  main.cpp
  model_source.cpp
  info_command.cpp
  dynamics_command.cpp
  check_command.cpp
  hybrid_info.cpp
  hybrid_vectors.cpp
  hybrid_run.cpp
  state_command.cpp
  idyn_command.cpp
  fdyn_command.cpp
  analyze_command.cpp
)
target_link_libraries(spindle_cli PRIVATE spindle spindle_cli_util ${SPINDLE_CLI11})
if(SPINDLE_PYTHON)
  target_compile_definitions(spindle_cli PRIVATE SPINDLE_PYTHON_EXECUTABLE="${SPINDLE_PYTHON_EXECUTABLE}"
                                                 SPINDLE_PYTHON_DIR="${SPINDLE_PYTHON_DIR}")
  add_dependencies(spindle_cli spindle_python)
endif()
set_target_properties(spindle_cli PROPERTIES
  OUTPUT_NAME spindle
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
)
