<?xml version="1.0"?>
<!-- A two-finger parallel gripper, 8 cm stroke: the hand of the "your own robot and hand"
     example. Its root link gripper_base is bolted to the arm's flange (robot file: attach);
     z points out of the gripper, the fingers close along y. Lengths in metres. -->
<robot name="parallel_gripper">
  <link name="gripper_base">
    <collision>
      <origin xyz="0 0 0.035"/>
      <geometry><box size="0.05 0.12 0.07"/></geometry>
    </collision>
  </link>
  <link name="finger_left">
    <collision>
      <origin xyz="0 0.006 0.025"/>
      <geometry><box size="0.02 0.012 0.05"/></geometry>
    </collision>
  </link>
  <link name="finger_right">
    <collision>
      <origin xyz="0 -0.006 0.025"/>
      <geometry><box size="0.02 0.012 0.05"/></geometry>
    </collision>
  </link>
  <link name="gripper_tcp"/>
  <!-- Each finger moves 0 (closed) .. 0.04 m (open) away from the centre line. -->
  <joint name="finger_left_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="finger_left"/>
    <origin xyz="0 0 0.07"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" effort="40" velocity="0.1"/>
  </joint>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="finger_right"/>
    <origin xyz="0 0 0.07"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" effort="40" velocity="0.1"/>
  </joint>
  <!-- The tool centre point: between the finger pads, 10 cm out of the flange. -->
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_base"/>
    <child link="gripper_tcp"/>
    <origin xyz="0 0 0.1"/>
  </joint>
</robot>
