#pragma once
// The picture of a closed-loop run: its final SLAM map cropped to what was observed, the SLAM
// path (orange) and the true path (blue), home (green) and where the robot really ended (red); in
// the maze explorer also where the simulator put the robot (red), the paths broken at the jump.
#include <string>

#include "evaluation/closed_loop_eval.hpp"

namespace botlab::evaluation {

/// Writes the PNG; throws on an I/O error. Needs run.final_map.
void save_run_picture(const RunSummary& run, const RunEvaluation& evaluation, const std::string& png_path);

}  // namespace botlab::evaluation
