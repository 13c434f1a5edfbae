<?xml version="1.0"?>
<!--
  MST110CR-class crawler carrier (rotating dump body) for the tandem twin.

  Frames: base_link at the track centre on the ground, x forward, z up. The upper
  structure (cab and vessel) turns 360 degrees on swing_joint; vessel_joint is the
  dump hinge at the rear of the bed, 0 (down) to 60 degrees (axis -y: positive raises
  the front of the vessel).

  Sources and assumptions:
  - Morooka MST-110CR data: 11 t maximum payload, about 6 m3 heaped body, 360 degree
    rotating upper, travel up to 10 km/h (we use 2.2 m/s), width about 2.9 m.
  - Bed inner size 3.6 m x 2.1 m, walls 0.85 m, floor 1.6 m above ground: 6.4 m3
    struck, 6.1 m3 at 11 t of soil at 1,800 kg/m3. Bed centre 1.0 m behind the track
    centre (site "conventions").
  - Vessel raise about 8 s to 60 degrees (0.13 rad/s); swing 0.6 rad/s; accelerations
    are assumptions.
-->
<robot name="mst110cr">
  <link name="base_link">
    <collision name="tracks">
      <origin xyz="0 0 0.325" rpy="0 0 0"/>
      <geometry><box size="4.1 2.5 0.65"/></geometry>
    </collision>
  </link>
  <link name="upper_body">
    <collision name="frame">
      <origin xyz="-0.3 0 0.3" rpy="0 0 0"/>
      <geometry><box size="4.8 2.3 0.6"/></geometry>
    </collision>
  </link>
  <link name="cab">
    <collision name="cab">
      <origin xyz="0 0 0.8" rpy="0 0 0"/>
      <geometry><box size="1.3 2.2 1.6"/></geometry>
    </collision>
  </link>
  <link name="vessel">
    <collision name="floor">
      <origin xyz="1.8 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="3.6 2.1 0.1"/></geometry>
    </collision>
    <collision name="wall_left">
      <origin xyz="1.8 1.1 0.425" rpy="0 0 0"/>
      <geometry><box size="3.6 0.1 0.85"/></geometry>
    </collision>
    <collision name="wall_right">
      <origin xyz="1.8 -1.1 0.425" rpy="0 0 0"/>
      <geometry><box size="3.6 0.1 0.85"/></geometry>
    </collision>
    <collision name="wall_front">
      <origin xyz="3.65 0 0.425" rpy="0 0 0"/>
      <geometry><box size="0.1 2.3 0.85"/></geometry>
    </collision>
    <collision name="tailgate">
      <origin xyz="-0.05 0 0.425" rpy="0 0 0"/>
      <geometry><box size="0.1 2.3 0.85"/></geometry>
    </collision>
  </link>

  <joint name="swing_joint" type="continuous">
    <parent link="base_link"/>
    <child link="upper_body"/>
    <origin xyz="0 0 0.65" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="30000" velocity="0.6"/>
  </joint>
  <joint name="cab_joint" type="fixed">
    <parent link="upper_body"/>
    <child link="cab"/>
    <origin xyz="1.6 0 0.6" rpy="0 0 0"/>
  </joint>
  <joint name="vessel_joint" type="revolute">
    <parent link="upper_body"/>
    <child link="vessel"/>
    <origin xyz="-2.8 0 0.95" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.047" effort="200000" velocity="0.13"/>
  </joint>

  <tandem type="carrier" payload_kg="11000" bed_length_m="3.6" bed_width_m="2.1"
          bed_wall_m="0.85">
    <actuator joint="swing_joint" max_acceleration="0.4"/>
    <actuator joint="vessel_joint" max_acceleration="0.3"/>
    <!-- Loaded (11 t aboard) the tracks' top speed drops, as on the MST-110CR's
         two-speed travel: empty 2.2 m/s, full 1.8 m/s. -->
    <!-- The tracks' footprint (the tracks box above), and the ground they take: the
         steepest slope (rise over run; MST-110CR 30 degrees, ZX200 35 degrees, as their
         data sheets' gradeability) and the highest step. -->
    <tracks max_speed="2.2" loaded_max_speed="1.8" max_acceleration="0.5" max_yaw_rate="0.5"
            max_yaw_acceleration="0.4"
            length_m="4.1" width_m="2.5" max_grade="0.58" max_step_m="0.3"/>
  </tandem>
</robot>
