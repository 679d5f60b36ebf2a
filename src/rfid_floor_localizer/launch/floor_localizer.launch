<launch>
  <!-- The floor localizer with the documented defaults; floor_map defaults to the simulator's NaviFloor. -->
  <arg name="floor_map" default="$(find rfid_floor_localizer)/config/navifloor_floor.yaml"/>
  <arg name="estimators" default="mcpf,qekf,qefir"/>
  <arg name="primary" default="qefir"/>
  <!-- Parameter file written by calibrate_floor from a calibration drive (empty: the defaults). -->
  <arg name="calibration_file" default=""/>
  <node pkg="rfid_floor_localizer" type="rfid_floor_localizer" name="rfid_floor_localizer" output="screen">
    <rosparam command="load" file="$(find rfid_floor_localizer)/config/floor_localizer.yaml"/>
    <rosparam if="$(eval calibration_file != '')" command="load" file="$(arg calibration_file)"/>
    <param name="floor_map" value="$(arg floor_map)"/>
    <param name="estimators" value="$(arg estimators)"/>
    <param name="primary" value="$(arg primary)"/>
  </node>
</launch>
