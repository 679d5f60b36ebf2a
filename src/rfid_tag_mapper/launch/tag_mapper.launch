<launch>
  <!-- The tag mapper with the documented defaults; pass the antenna model (learn_antenna_model output). -->
  <arg name="model_file"/>
  <arg name="map_file" default=""/>
  <arg name="pose_source" default="tf"/>
  <node pkg="rfid_tag_mapper" type="rfid_tag_mapper" name="rfid_tag_mapper" output="screen">
    <rosparam command="load" file="$(find rfid_tag_mapper)/config/tag_mapper.yaml"/>
    <param name="model_file" value="$(arg model_file)"/>
    <param name="map_file" value="$(arg map_file)"/>
    <param name="pose_source" value="$(arg pose_source)"/>
  </node>
</launch>
