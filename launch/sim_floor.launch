<launch>
  <!-- Hess & Roehrig floor localization on the simulator: Mecanum robot on the NaviFloor grid (1000 HF tags),
       the HF reader looking down (/rfid/floor_reads) and the floor localizer running MCPF, QEKF and QEFIR
       (/rfid_floor/<estimator>/pose; QEFIR owns tf map -> odom; /rfid_floor/floor_tags markers).
       roslaunch launch/sim_floor.launch [rviz:=true] [scenario:=navifloor_square_cw5] [seed:=1] [speed:=1] -->
  <arg name="rviz" default="false"/>
  <arg name="speed" default="1"/>  <!-- > 1: simulated time running this many times faster than real time -->
  <arg name="scenario" default="navifloor_square_cw5"/>
  <arg name="seed" default="1"/>
  <arg name="floor_map" default="$(find rfid_floor_localizer)/config/navifloor_floor.yaml"/>

  <include file="$(dirname)/include/sim_clock.xml">
    <arg name="speed" value="$(arg speed)"/>
  </include>
  <include file="$(find rfid_sim_reader)/launch/sim_hf.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(dirname)/include/floor_localizer.xml">
    <arg name="floor_map" value="$(arg floor_map)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(dirname)/include/paths.xml"/>
  <include file="$(dirname)/include/floor_paths.xml"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/rviz/floor.rviz"/>
</launch>
