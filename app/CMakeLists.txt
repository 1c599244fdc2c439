# The command-line program needs only the core, so it builds without Qt.
add_executable(samuel
  cli/main.cpp
  cli/cmd_layout.cpp
  cli/cmd_bench.cpp
  cli/cmd_check.cpp
  cli/cmd_test.cpp
  cli/cmd_learn.cpp
  cli/cmd_replay.cpp
)
target_include_directories(samuel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(samuel PRIVATE samuel_core CLI11::CLI11 samuel_warnings)
install(TARGETS samuel RUNTIME DESTINATION bin)
