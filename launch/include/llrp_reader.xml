<launch>
  <!-- rfid_llrp's llrp_reader with its documented defaults (config/llrp_reader.yaml); the arguments set what a
       pipeline must choose. Publishes rfid_msgs/Inventory rounds on /rfid/inventory. -->
  <arg name="host"/>
  <arg name="port" default=""/>  <!-- "": config/llrp_reader.yaml's (5084) -->
  <arg name="antenna_ports" default="[1, 2]"/>
  <arg name="antenna_frames" default="[rfid_antenna_bottom, rfid_antenna_top]"/>
  <arg name="tx_power" default=""/>  <!-- "": config/llrp_reader.yaml's (0.0) -->
  <arg name="round_duration" default=""/>  <!-- "": config/llrp_reader.yaml's (0.5) -->
  <arg name="impinj_extensions" default="auto"/>
  <arg name="clock" default="offset"/>
  <arg name="base_frame" default="base_link"/>
  <arg name="reconnect_max" default=""/>  <!-- "": config/llrp_reader.yaml's (8.0) -->
  <arg name="output_topic" default="/rfid/inventory"/>
  <node pkg="rfid_llrp" type="llrp_reader" name="llrp_reader" output="screen">
    <rosparam command="load" file="$(find rfid_llrp)/config/llrp_reader.yaml"/>
    <param name="host" value="$(arg host)"/>
    <param if="$(eval port != '')" name="port" value="$(arg port)"/>
    <rosparam param="antenna_ports" subst_value="true">$(arg antenna_ports)</rosparam>
    <rosparam param="antenna_frames" subst_value="true">$(arg antenna_frames)</rosparam>
    <param if="$(eval tx_power != '')" name="tx_power" value="$(arg tx_power)"/>
    <param if="$(eval round_duration != '')" name="round_duration" value="$(arg round_duration)"/>
    <param name="impinj_extensions" value="$(arg impinj_extensions)"/>
    <param name="clock" value="$(arg clock)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param if="$(eval reconnect_max != '')" name="reconnect_max" value="$(arg reconnect_max)"/>
    <param name="output_topic" value="$(arg output_topic)"/>
  </node>
</launch>
