<launch>
  <!-- Liu et al. 3D tag mapping on the simulator: differential-drive robot following the scenario path, the
       AMCL stand-in (tf map -> odom, /amcl_pose), the stereo antenna pair as static tf from the scenario, the
       simulated UHF reader (/rfid/inventory) and the tag mapper (/rfid/tag_map, markers, particles).
       roslaunch launch/sim_tag_mapping.launch [rviz:=true] [scenario:=liu_b110] [world:=] [seed:=1] [speed:=1]
       reader:=llrp: the simulated reader speaks LLRP on localhost:llrp_port (sim_llrp_reader) and rfid_llrp's
       llrp_reader publishes /rfid/inventory from it, the whole pipeline through the real protocol. -->
  <arg name="rviz" default="false"/>
  <arg name="speed" default="1"/>  <!-- > 1: simulated time running this many times faster than real time -->
  <arg name="scenario" default="liu_b110"/>
  <arg name="world" default=""/>
  <arg name="seed" default="1"/>
  <arg name="model_file" default="$(find rfid_sensor_model)/models/liu_3d_combined.yaml"/>
  <arg name="pose_source" default="tf"/>
  <arg name="map_file" default=""/>
  <arg name="reader" default="sim"/>  <!-- sim: sim_uhf_reader publishes /rfid/inventory; llrp: through LLRP -->
  <arg name="llrp_port" default="5084"/>
  <arg name="llrp_antenna_ports" default="[1, 2]"/>  <!-- scenario antenna i is port i + 1 -->
  <arg name="llrp_antenna_frames" default="[rfid_antenna_bottom, rfid_antenna_top]"/>
  <arg name="check_reader" value="$(eval reader in ['sim', 'llrp'] or arg('reader_must_be_sim_or_llrp'))"/>

  <include file="$(dirname)/include/sim_clock.xml">
    <arg name="speed" value="$(arg speed)"/>
  </include>
  <include if="$(eval reader == 'sim')" file="$(find rfid_sim_reader)/launch/sim_uhf.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <group if="$(eval reader == 'llrp')">
    <include file="$(find rfid_sim_reader)/launch/sim_llrp.launch">
      <arg name="scenario" value="$(arg scenario)"/>
      <arg name="world" value="$(arg world)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="port" value="$(arg llrp_port)"/>
    </include>
    <!-- the simulator's reader clock is ROS time: the reader's timestamps are used as they are -->
    <include file="$(dirname)/include/llrp_reader.xml">
      <arg name="host" value="127.0.0.1"/>
      <arg name="port" value="$(arg llrp_port)"/>
      <arg name="antenna_ports" value="$(arg llrp_antenna_ports)"/>
      <arg name="antenna_frames" value="$(arg llrp_antenna_frames)"/>
      <arg name="clock" value="reader"/>
      <arg name="reconnect_max" value="1.0"/>
    </include>
  </group>
  <include file="$(dirname)/include/tag_mapper.xml">
    <arg name="model_file" value="$(arg model_file)"/>
    <arg name="pose_source" value="$(arg pose_source)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="map_file" value="$(arg map_file)"/>
  </include>
  <include file="$(dirname)/include/paths.xml"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/rviz/tag_mapping.rviz"/>
</launch>
