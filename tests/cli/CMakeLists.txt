# Tests of the `spindle` command-line tool: they run the built binary on the bundled models.
if(NOT TARGET spindle_cli)
  return()  # CLI11 missing: no tool to test
endif()

spindle_test(test_cli
  cli_runner.cpp
  mini_json.cpp
  test_vector_parse.cpp
  test_json_writer.cpp
  test_cli_info.cpp
  test_cli_dynamics.cpp
  test_cli_check.cpp
  test_cli_errors.cpp
  test_csv_table.cpp
  test_cli_hybrid_info.cpp
  test_cli_hybrid_dynamics.cpp
  test_cli_hybrid_csv.cpp
  test_cli_hybrid_errors.cpp
  test_cli_fdyn_methods.cpp
)
target_link_libraries(test_cli PRIVATE spindle_cli_util)
target_compile_definitions(test_cli PRIVATE SPINDLE_CLI_EXE="$<TARGET_FILE:spindle_cli>")
add_dependencies(test_cli spindle_cli)
