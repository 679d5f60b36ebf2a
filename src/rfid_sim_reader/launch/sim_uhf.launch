<launch>
  <!-- Live UHF simulation: robot (path or /cmd_vel), AMCL stand-in, antenna tfs and the UHF reader.
       roslaunch rfid_sim_reader sim_uhf.launch scenario:=liu_b110 seed:=1 -->
  <arg name="scenario" default="liu_b110"/>
  <arg name="world" default=""/>
  <arg name="seed" default="0"/>
  <arg name="use_cmd_vel" default="false"/>
  <node pkg="rfid_sim_reader" type="sim_robot" name="sim_robot" output="screen">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="use_cmd_vel" value="$(arg use_cmd_vel)"/>
  </node>
  <node pkg="rfid_sim_reader" type="sim_uhf_reader" name="sim_uhf_reader" output="screen">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="world" value="$(arg world)" if="$(eval arg('world') != '')"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
