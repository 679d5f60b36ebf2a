<launch>
  <!-- Live NaviFloor simulation: Mecanum robot and the KTS SRR1356 floor reader.
       roslaunch rfid_sim_reader sim_hf.launch scenario:=navifloor_square_cw5 -->
  <arg name="scenario" default="navifloor_square_cw5"/>
  <arg name="seed" default="0"/>
  <arg name="use_cmd_vel" default="false"/>
  <node pkg="rfid_sim_reader" type="sim_robot" name="sim_robot" output="screen">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="use_cmd_vel" value="$(arg use_cmd_vel)"/>
  </node>
  <node pkg="rfid_sim_reader" type="sim_hf_reader" name="sim_hf_reader" output="screen">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
