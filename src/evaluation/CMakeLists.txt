# Evaluation of whole closed-loop runs (the stack exploring a world) from their LCM logs: above
# the algorithm libraries, which it does not depend on.
botlab_library(botlab_evaluation SOURCES closed_loop_eval.cpp run_picture.cpp PUBLIC_DEPS botlab_common botlab_viz)
add_library(botlab_closed_loop_eval ALIAS botlab_evaluation)  # the library's former name

botlab_executable(explore_eval SOURCES apps/explore_eval_main.cpp DEPS botlab_evaluation botlab_viz nlohmann_json::nlohmann_json)
