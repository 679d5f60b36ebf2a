<launch>
  <!-- The floor localizer (rfid_floor_localizer) with all three estimators; qefir provides tf map -> odom. -->
  <arg name="floor_map" default="$(find rfid_floor_localizer)/config/navifloor_floor.yaml"/>
  <arg name="seed" default="1"/>
  <arg name="estimators" default="[mcpf, qekf, qefir]"/>
  <!-- "" keeps config/floor_localizer.yaml's reorder_delay (0.1 s of stamp time) -->
  <arg name="reorder_delay" default=""/>
  <node pkg="rfid_floor_localizer" type="rfid_floor_localizer" name="rfid_floor_localizer" output="screen">
    <rosparam command="load" file="$(find rfid_floor_localizer)/config/floor_localizer.yaml"/>
    <param name="floor_map" value="$(arg floor_map)"/>
    <param name="seed" value="$(arg seed)"/>
    <rosparam param="estimators" subst_value="true">$(arg estimators)</rosparam>
    <param if="$(eval reorder_delay != '')" name="reorder_delay" value="$(arg reorder_delay)" type="double"/>
  </node>
</launch>
