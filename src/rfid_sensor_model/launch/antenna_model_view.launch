<launch>
  <!-- Shows a learned antenna model in rviz as a PointCloud2 coloured by p(d) (Fixed Frame: the antenna). -->
  <arg name="model" default="$(find rfid_sensor_model)/models/liu_3d_combined.yaml" />
  <arg name="frame_id" default="rfid_antenna_top" />
  <node pkg="rfid_sensor_model" type="antenna_model_view" name="antenna_model_view" output="screen">
    <rosparam file="$(find rfid_sensor_model)/config/antenna_model_view.yaml" />
    <param name="model" value="$(arg model)" />
    <param name="frame_id" value="$(arg frame_id)" />
  </node>
</launch>
