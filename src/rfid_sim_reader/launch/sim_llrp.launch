<launch>
  <!-- Live UHF simulation served over LLRP: robot (path or /cmd_vel), AMCL stand-in, antenna tfs and
       sim_llrp_reader, an LLRP reader on localhost:port whose rounds are sim_uhf_reader's for the seed.
       roslaunch rfid_sim_reader sim_llrp.launch scenario:=liu_b110 seed:=1 port:=5084
       An LLRP client (rfid_llrp's llrp_reader, host 127.0.0.1) turns them into /rfid/inventory. -->
  <arg name="scenario" default="liu_b110"/>
  <arg name="world" default=""/>
  <arg name="seed" default="0"/>
  <arg name="use_cmd_vel" default="false"/>
  <arg name="port" default="5084"/>
  <arg name="impinj" default="true"/>
  <arg name="inventory_topic" default=""/>  <!-- also publish the rounds directly there (comparisons) -->
  <node pkg="rfid_sim_reader" type="sim_robot" name="sim_robot" output="screen">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="use_cmd_vel" value="$(arg use_cmd_vel)"/>
  </node>
  <node pkg="rfid_sim_reader" type="sim_llrp_reader" name="sim_llrp_reader" output="screen">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="world" value="$(arg world)" if="$(eval arg('world') != '')"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="port" value="$(arg port)"/>
    <param name="impinj" value="$(arg impinj)"/>
    <param name="inventory_topic" value="$(arg inventory_topic)" if="$(eval arg('inventory_topic') != '')"/>
  </node>
</launch>
