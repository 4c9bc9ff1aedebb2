# Every dependency is a Debian 12 package installed by scripts/setup.sh; nothing is downloaded.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Ceres REQUIRED)  # the pose graph (slam/pose_graph.cpp)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs dnn videoio)

# LCM ships no CMake config on Debian and its pkg-config file needs glib's -dev packages.
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
add_library(lcm::lcm UNKNOWN IMPORTED)
set_target_properties(lcm::lcm PROPERTIES
  IMPORTED_LOCATION ${LCM_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${LCM_INCLUDE_DIR})

# urdfdom's exported variables differ between versions: wrap them in one target.
add_library(botlab_urdfdom INTERFACE)
target_include_directories(botlab_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(botlab_urdfdom INTERFACE ${urdfdom_LIBRARIES})

add_library(botlab_opencv INTERFACE)
target_include_directories(botlab_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(botlab_opencv INTERFACE ${OpenCV_LIBS})

# AprilTag (libapriltag-dev ships only a pkg-config file): the simulator's tag faces, mbot_vision.
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET GLOBAL apriltag)
