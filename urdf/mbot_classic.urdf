<?xml version="1.0"?>
<!-- MBot Classic (UMich ROB 550), geometry from docs/protocol.md §4.
     Wheel radius 0.04185 m; wheel centres 0.07786 m either side of the robot centre (track 0.15572 m);
     footprint diameter 0.205 m; RPLidar A1 on top, at the rotation centre, facing forward.
     Wheels are mirror-mounted: both joints turn about +y in their own frame, so driving forward turns
     the left motor positive and the right motor negative (the right joint is flipped about z). -->
<robot name="mbot_classic">
  <link name="base_footprint"/>

  <link name="base_link">
    <visual>
      <geometry><cylinder radius="0.1025" length="0.12"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.1025" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>

  <link name="left_wheel">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.04185" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_footprint"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.07786 0.04185" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="right_wheel">
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.04185" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_footprint"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.07786 0.04185" rpy="0 0 3.14159265"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="caster"/>
  <joint name="caster_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="caster"/>
    <origin xyz="-0.07 0 0.01" rpy="0 0 0"/>
  </joint>

  <link name="lidar_link">
    <visual>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </visual>
  </link>
  <joint name="lidar_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="lidar_link"/>
    <origin xyz="0 0 0.16" rpy="0 0 0"/>
  </joint>
  <!-- The MBot's camera, at the front, 10 cm above the floor, tilted 10 degrees down (positive pitch
       turns +x towards -z). camera_link is x forward, y left, z up; the optical frame (z forward,
       x right, y down) follows from it. Intrinsics (1280 x 720 at 20 fps, fx = fy = 1729,
       cx = 668, cy = 317) are vision::CameraParams' defaults, scaled to the render size. -->
  <link name="camera_link">
    <visual>
      <geometry><box size="0.02 0.03 0.03"/></geometry>
    </visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="camera_link"/>
    <origin xyz="0.09 0 0.1" rpy="0 0.17453293 0"/>
  </joint>

</robot>
