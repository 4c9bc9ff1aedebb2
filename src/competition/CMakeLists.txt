# The competition's two tasks (speed run, maze explorer): scoring a run from its LCM log.
botlab_library(botlab_competition SOURCES score.cpp PUBLIC_DEPS botlab_common)

botlab_executable(competition_eval SOURCES apps/competition_eval_main.cpp
  DEPS botlab_competition botlab_evaluation botlab_slam botlab_sim_world botlab_viz nlohmann_json::nlohmann_json)
