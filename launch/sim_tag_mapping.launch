<launch>
  <!-- Liu et al. 3D tag mapping on the simulator: differential-drive robot following the scenario path, the
       AMCL stand-in (tf map -> odom, /amcl_pose), the stereo antenna pair as static tf from the scenario, the
       simulated UHF reader (/rfid/inventory) and the tag mapper (/rfid/tag_map, markers, particles).
       roslaunch launch/sim_tag_mapping.launch [rviz:=true] [scenario:=liu_b110] [world:=] [seed:=1] [speed:=1] -->
  <arg name="rviz" default="false"/>
  <arg name="speed" default="1"/>  <!-- > 1: simulated time running this many times faster than real time -->
  <arg name="scenario" default="liu_b110"/>
  <arg name="world" default=""/>
  <arg name="seed" default="1"/>
  <arg name="model_file" default="$(find rfid_sensor_model)/models/liu_3d_combined.yaml"/>
  <arg name="pose_source" default="tf"/>
  <arg name="map_file" default=""/>

  <include file="$(dirname)/include/sim_clock.xml">
    <arg name="speed" value="$(arg speed)"/>
  </include>
  <include file="$(find rfid_sim_reader)/launch/sim_uhf.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(dirname)/include/tag_mapper.xml">
    <arg name="model_file" value="$(arg model_file)"/>
    <arg name="pose_source" value="$(arg pose_source)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="map_file" value="$(arg map_file)"/>
  </include>
  <include file="$(dirname)/include/paths.xml"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/rviz/tag_mapping.rviz"/>
</launch>
