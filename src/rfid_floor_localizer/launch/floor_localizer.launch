<launch>
  <!-- The floor localizer with the documented defaults; floor_map defaults to the simulator's NaviFloor. -->
  <arg name="floor_map" default="$(find rfid_floor_localizer)/config/navifloor_floor.yaml"/>
  <arg name="estimators" default="mcpf,qekf,qefir"/>
  <arg name="primary" default="qefir"/>
  <node pkg="rfid_floor_localizer" type="rfid_floor_localizer" name="rfid_floor_localizer" output="screen">
    <rosparam command="load" file="$(find rfid_floor_localizer)/config/floor_localizer.yaml"/>
    <param name="floor_map" value="$(arg floor_map)"/>
    <param name="estimators" value="$(arg estimators)"/>
    <param name="primary" value="$(arg primary)"/>
  </node>
</launch>
