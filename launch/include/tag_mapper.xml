<launch>
  <!-- The tag mapper (rfid_tag_mapper) with its documented defaults; shared by sim, replay and robot launches. -->
  <arg name="model_file" default="$(find rfid_sensor_model)/models/liu_3d_combined.yaml"/>
  <arg name="pose_source" default="tf"/>
  <arg name="seed" default="0"/>
  <arg name="map_file" default=""/>
  <arg name="compact" default="true"/>
  <arg name="threads" default=""/>  <!-- "": config/tag_mapper.yaml's (1) -->
  <arg name="publish_rate" default="1.0"/>
  <arg name="base_frame" default="base_link"/>
  <arg name="map_frame" default="map"/>
  <arg name="amcl_pose_topic" default="/amcl_pose"/>
  <arg name="odom_topic" default="/odom"/>
  <arg name="inventory_topic" default="/rfid/inventory"/>
  <arg name="tf_wait" default=""/>  <!-- "" = config/tag_mapper.yaml's -->
  <arg name="amcl_latency" default=""/>  <!-- "" = config/tag_mapper.yaml's -->
  <node pkg="rfid_tag_mapper" type="rfid_tag_mapper" name="rfid_tag_mapper" output="screen">
    <rosparam command="load" file="$(find rfid_tag_mapper)/config/tag_mapper.yaml"/>
    <param name="model_file" value="$(arg model_file)"/>
    <param name="pose_source" value="$(arg pose_source)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="map_file" value="$(arg map_file)"/>
    <param name="compact/enabled" value="$(arg compact)"/>
    <param if="$(eval threads != '')" name="threads" value="$(arg threads)"/>
    <param name="publish_rate" value="$(arg publish_rate)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param if="$(eval tf_wait != '')" name="tf_wait" value="$(arg tf_wait)"/>
    <param if="$(eval amcl_latency != '')" name="amcl_latency" value="$(arg amcl_latency)"/>
    <remap from="amcl_pose" to="$(arg amcl_pose_topic)"/>
    <remap from="odom" to="$(arg odom_topic)"/>
    <remap from="rfid/inventory" to="$(arg inventory_topic)"/>
  </node>
</launch>
