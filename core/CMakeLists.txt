# samuel_core: the simulator, rule language and learner. No Qt here, ever.
add_library(samuel_core STATIC
  config_reader.cpp
  resources.cpp
  parallel.cpp
  allocator.cpp
  rules/rule_set.cpp
  rules/rule_text.cpp
  rules/rule_print.cpp
  rules/intervals.cpp
  learn/ga/interpreter.cpp
  learn/ga/keep.cpp
  learn/measure/trials.cpp
  learn/measure/stats.cpp
  learn/measure/transfer.cpp
  learn/run/experiment.cpp
  learn/run/experiment_file.cpp
  learn/ga/operators.cpp
  learn/ga/selection.cpp
  learn/ga/population.cpp
  learn/ga/evaluation.cpp
  learn/ga/crossover.cpp
  learn/ga/variation.cpp
  learn/ga/generation.cpp
  learn/ga/learner.cpp
  learn/measure/protocol.cpp
  learn/run/checkpoint.cpp
  learn/run/intervention.cpp
  learn/ga/ledger.cpp
  learn/run/run_directory.cpp
  learn/polish/polish_genes.cpp
  learn/polish/polish.cpp
  learn/polish/lamarck.cpp
  sweep/sweep_plan.cpp
  sweep/sweep_run.cpp
  sweep/sweep_table.cpp
  learn/run/curve_csv.cpp
  learn/measure/fresh_retest.cpp
  learn/run/experiment_sections.cpp
  rules/attributes.cpp
  sim/layout.cpp
  sim/profile.cpp
  sim/sensors.cpp
  sim/sensor_casts.cpp
  sim/world.cpp
  sim/episode.cpp
  sim/baselines.cpp
  robot/messages.cpp
  robot/topics.cpp
  robot/stand_in.cpp
  robot/robot_spec.cpp
  robot/robot_state.cpp
  robot/scan.cpp
  robot/host_trial.cpp
  robot/room_setup.cpp
  robot/robot_guess.cpp
  reference/mlp_policy.cpp
  reference/reference_learner.cpp
  reference/reference_run.cpp
  distill/rule_tree.cpp
  distill/distill.cpp
  distill/distill_text.cpp
)
# One include root: every include names its layer (core/…, app/…, editor/…, simview/…).
target_include_directories(samuel_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(samuel_core PRIVATE SAMUEL_SOURCE_RESOURCES="${SAMUEL_RESOURCE_DIR}")
target_link_libraries(samuel_core
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE box2d::box2d Eigen3::Eigen TBB::tbb Pagmo::pagmo samuel_warnings)
