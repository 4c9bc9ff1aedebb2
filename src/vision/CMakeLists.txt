# Vision: the pinhole camera model (shared with the simulator's renderer), the detector (OpenCV dnn
# on a small ONNX model, models/), cone ranging, AprilTag blocks, the evaluation, and the
# mbot_vision process.
botlab_library(botlab_vision_geometry
  SOURCES pinhole.cpp cone_ranging.cpp detection.cpp
  PUBLIC_DEPS botlab_common botlab_opencv Eigen3::Eigen
  PRIVATE_DEPS botlab_urdfdom)

botlab_library(botlab_vision
  SOURCES detector.cpp tag_detector.cpp hsv_baseline.cpp evaluation.cpp frame_codec.cpp vision_pipeline.cpp
          vision_messages.cpp
  PUBLIC_DEPS botlab_vision_geometry botlab_msgs botlab_opencv
  PRIVATE_DEPS PkgConfig::APRILTAG)
target_compile_definitions(botlab_vision PRIVATE BOTLAB_REPO_DIR="${PROJECT_SOURCE_DIR}")

botlab_executable(mbot_vision SOURCES apps/vision_main.cpp DEPS botlab_vision)
botlab_executable(vision_eval SOURCES apps/vision_eval_main.cpp DEPS botlab_vision)
