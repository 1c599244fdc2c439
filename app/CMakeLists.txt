# The command-line program needs only the core, so it builds without Qt.
add_executable(samuel
  cli/main.cpp
  cli/cmd_layout.cpp
  cli/cmd_bench.cpp
  cli/cmd_check.cpp
  cli/cmd_test.cpp
  cli/cmd_polish.cpp
  cli/cmd_distill.cpp
  cli/cmd_learn.cpp
  cli/cmd_sweep.cpp
  cli/interrupt.cpp
  cli/cmd_replay.cpp
  cli/trial_subject.cpp
)
target_include_directories(samuel PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(samuel PRIVATE samuel_core CLI11::CLI11 samuel_warnings)
# The version, from project(), only where it is printed (a global define would rebuild all).
set_source_files_properties(cli/main.cpp studio/shell/main_window_help.cpp studio/shell/main.cpp
                            PROPERTIES COMPILE_DEFINITIONS SAMUEL_VERSION="${PROJECT_VERSION}")
install(TARGETS samuel RUNTIME DESTINATION bin)
# Sweeps across ranks (samuel sweep under mpirun or srun) when MPI is here; without it the
# same command runs on one machine's threads.
if(MPI_CXX_FOUND)
  target_sources(samuel PRIVATE cli/mpi_job.cpp cli/sweep_mpi.cpp)
  target_link_libraries(samuel PRIVATE MPI::MPI_CXX)
  target_compile_definitions(samuel PRIVATE SAMUEL_HAVE_MPI)
endif()

if(SAMUEL_WITH_QT)
  # samuel_app: the main window, charts, run controls; the executables stay thin.
  add_library(samuel_app STATIC
    studio/run/learner_controller.cpp
    studio/run/run_state.cpp
    studio/common/notice.cpp
    studio/common/window_size.cpp
    studio/shell/main_window_help.cpp
    studio/shell/studio_command.cpp
    studio/shell/studio_modes.cpp
    studio/run/learning_curve_chart.cpp
    studio/run/learning_curve_chart_references.cpp
    studio/common/chart_export.cpp
    studio/common/export_size_dialog.cpp
    studio/common/job_dialog.cpp
    studio/measure/compare_learners_window.cpp
    studio/measure/sweep_window.cpp
    studio/measure/transfer_window.cpp
    studio/measure/transfer_window_chart.cpp
    studio/edit/polish_dialog.cpp
    studio/edit/rule_editor_polish.cpp
    studio/edit/distill_dialog.cpp
    studio/edit/rule_editor_distill.cpp
    studio/shell/main_window_sweep.cpp
    studio/shell/main_window_transfer.cpp
    studio/shell/own_windows.cpp
    studio/run/population_model.cpp
    studio/run/instruments_panel.cpp
    studio/edit/rule_editor_window.cpp
    studio/edit/rule_editor_menus.cpp
    studio/robot/robot_panel.cpp
    studio/robot/robot_panel_series.cpp
    studio/robot/robot_panel_operator.cpp
    studio/robot/robot_panel_layout.cpp
    studio/robot/robot_operator_bar.cpp
    studio/edit/test_drive_panel.cpp
    studio/edit/seed_composer.cpp
    studio/common/rule_reference_dialog.cpp
    studio/shell/user_guide_window.cpp
    studio/player/episode_player.cpp
    studio/player/watch_target.cpp
    studio/player/sensor_panel.cpp
    studio/player/playback_bar.cpp
    studio/edit/experiment_dialog.cpp
    studio/shell/main_window.cpp
    studio/shell/main_window_menus.cpp
    studio/shell/main_window_files.cpp
    studio/shell/main_window_run.cpp
    studio/shell/main_window_robot.cpp
    studio/run/past_run.cpp
    studio/run/expectation.cpp
  )
  target_include_directories(samuel_app PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(samuel_app
    PUBLIC samuel_core samuel_simview samuel_editor samuel_robotlink Qt6::Widgets Qt6::Charts Qt6::Svg
    PRIVATE samuel_warnings)

  # The robot link's transport and the robot stand-in (rosbridge v2 over Qt WebSockets).
  add_library(samuel_robotlink STATIC robot/robot_server.cpp robot/robot_client.cpp
              robot/deploy_record.cpp robot/line_reader.cpp
              robot/robot_server_generic.cpp robot/robot_client_host.cpp
              robot/robot_probe.cpp)
  target_include_directories(samuel_robotlink PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(samuel_robotlink PUBLIC samuel_core Qt6::Core Qt6::WebSockets
                        PRIVATE samuel_warnings)
  # `samuel deploy` speaks the robot link, so it exists in the Qt build only.
  target_sources(samuel PRIVATE cli/deploy/cmd_deploy.cpp cli/deploy/deploy_operator.cpp
                         cli/deploy/deploy_series.cpp
                         cli/cmd_robot.cpp)
  target_link_libraries(samuel PRIVATE samuel_robotlink)
  target_compile_definitions(samuel PRIVATE SAMUEL_HAVE_ROBOTLINK)
  add_executable(samuel-robotd robotd/main.cpp)
  target_link_libraries(samuel-robotd PRIVATE samuel_robotlink samuel_warnings)
  install(TARGETS samuel-robotd RUNTIME DESTINATION bin)

  add_executable(samuel-studio studio/shell/main.cpp)
  target_link_libraries(samuel-studio PRIVATE samuel_app samuel_warnings)
  install(TARGETS samuel-studio RUNTIME DESTINATION bin)
endif()
