<?xml version="1.0"?>
<!--
  ZX200-class hydraulic excavator (about 20 t) for the tandem twin.

  Frames: base_link at the track centre on the ground, x forward, z up. Joint values
  follow the site files' "conventions": boom_joint is the boom's elevation above
  horizontal (axis -y), arm_joint folds the arm down from the boom line and
  bucket_joint turns the bucket's pin-to-tip line down from the arm line (axis +y).

  Sources and assumptions:
  - Lengths from Hitachi ZX200-5G/-6 data (2.91 m arm variant rounded to the paper's
    values): boom 5.65 m, arm 2.89 m, bucket pin to tip 1.56 m, 0.8 m3 heaped bucket,
    undercarriage 4.45 m x 2.8 m. Boom foot 0.15 m ahead of the swing axis, 2.0 m up.
  - Swing speed: the brochure gives 13.3 min^-1 (1.39 rad/s); we use 1.2 rad/s as a
    loaded working speed. Travel: 5.5 / 3.6 km/h; we use 0.9 m/s.
  - Boom, arm and bucket speeds are assumptions that give a 15-20 s loading cycle, the
    figure usually quoted for this class. Accelerations are assumptions (hydraulic
    spool response of about 0.5 s to full speed).
-->
<robot name="zx200">
  <link name="base_link">
    <collision name="tracks">
      <origin xyz="0 0 0.475" rpy="0 0 0"/>
      <geometry><box size="4.45 2.8 0.95"/></geometry>
    </collision>
  </link>
  <link name="upper_body">
    <collision name="deck">
      <origin xyz="-0.6 0 0.55" rpy="0 0 0"/>
      <geometry><box size="2.9 2.7 1.1"/></geometry>
    </collision>
  </link>
  <link name="cab">
    <collision name="cab">
      <origin xyz="0 0 0.8" rpy="0 0 0"/>
      <geometry><box size="1.0 1.0 1.6"/></geometry>
    </collision>
  </link>
  <link name="boom">
    <collision name="boom">
      <origin xyz="2.825 0 0" rpy="0 0 0"/>
      <geometry><box size="5.3 0.6 0.7"/></geometry>
    </collision>
  </link>
  <link name="arm">
    <collision name="arm">
      <origin xyz="1.445 0 0" rpy="0 0 0"/>
      <geometry><box size="2.6 0.4 0.5"/></geometry>
    </collision>
  </link>
  <link name="bucket">
    <collision name="bucket">
      <origin xyz="0.8 0 0" rpy="0 0 0"/>
      <geometry><box size="1.3 1.0 0.7"/></geometry>
    </collision>
  </link>
  <link name="bucket_tip"/>

  <joint name="swing_joint" type="continuous">
    <parent link="base_link"/>
    <child link="upper_body"/>
    <origin xyz="0 0 0.95" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="70000" velocity="1.2"/>
  </joint>
  <joint name="cab_joint" type="fixed">
    <parent link="upper_body"/>
    <child link="cab"/>
    <origin xyz="0.5 0.85 1.1" rpy="0 0 0"/>
  </joint>
  <joint name="boom_joint" type="revolute">
    <parent link="upper_body"/>
    <child link="boom"/>
    <origin xyz="0.15 0 1.05" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.75" upper="1.2" effort="300000" velocity="0.35"/>
  </joint>
  <joint name="arm_joint" type="revolute">
    <parent link="boom"/>
    <child link="arm"/>
    <origin xyz="5.65 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.55" upper="2.75" effort="200000" velocity="0.5"/>
  </joint>
  <joint name="bucket_joint" type="revolute">
    <parent link="arm"/>
    <child link="bucket"/>
    <origin xyz="2.89 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.9" upper="1.35" effort="150000" velocity="0.9"/>
  </joint>
  <joint name="bucket_tip_joint" type="fixed">
    <parent link="bucket"/>
    <child link="bucket_tip"/>
    <origin xyz="1.56 0 0" rpy="0 0 0"/>
  </joint>

  <!-- What URDF has no element for. Accelerations in rad/s^2 and m/s^2. -->
  <tandem type="excavator" bucket_capacity_m3="0.8" bucket_width_m="1.0" dig_stroke_m="2.0">
    <!-- The twin's dig motion for the ZX200 class: bucket line angles (rad; 0 level,
         negative open), the tip's clearances (m) and speeds (m/s), and the share of the
         heaped capacity that ends the drag. -->
    <dig open_angle="-1.5" hold_angle="-0.2" drag_end_angle="0.15" lifted_angle="0.5"
         clearance_m="0.6" lift_height_m="1.4" min_radius_m="3.5" dig_speed="0.6"
         move_speed="1.2" full_share="0.98"/>
    <actuator joint="swing_joint" max_acceleration="0.6"/>
    <actuator joint="boom_joint" max_acceleration="0.7"/>
    <actuator joint="arm_joint" max_acceleration="1.0"/>
    <actuator joint="bucket_joint" max_acceleration="1.8"/>
    <!-- The tracks' footprint (the tracks box above), and the ground they take: the
         steepest slope (rise over run; MST-110CR 30 degrees, ZX200 35 degrees, as their
         data sheets' gradeability) and the highest step. -->
    <tracks max_speed="0.9" max_acceleration="0.4" max_yaw_rate="0.35" max_yaw_acceleration="0.3"
            length_m="4.45" width_m="2.8" max_grade="0.7" max_step_m="0.4"/>
  </tandem>
</robot>
