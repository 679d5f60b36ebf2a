<launch>
  <!-- Trails of the three floor estimators for rviz: /rfid_floor/<estimator>/path (see include/paths.xml for
       why scripts are started through launch-prefix). -->
  <node pkg="rostest" type="paramtest" name="mcpf_path" output="log"
        launch-prefix="/usr/bin/python3 $(dirname)/../scripts/odometry_path.py">
    <param name="type" value="pose"/>
    <remap from="odometry" to="/rfid_floor/mcpf/pose"/>
    <remap from="path" to="/rfid_floor/mcpf/path"/>
  </node>
  <node pkg="rostest" type="paramtest" name="qekf_path" output="log"
        launch-prefix="/usr/bin/python3 $(dirname)/../scripts/odometry_path.py">
    <param name="type" value="pose"/>
    <remap from="odometry" to="/rfid_floor/qekf/pose"/>
    <remap from="path" to="/rfid_floor/qekf/path"/>
  </node>
  <node pkg="rostest" type="paramtest" name="qefir_path" output="log"
        launch-prefix="/usr/bin/python3 $(dirname)/../scripts/odometry_path.py">
    <param name="type" value="pose"/>
    <remap from="odometry" to="/rfid_floor/qefir/pose"/>
    <remap from="path" to="/rfid_floor/qefir/path"/>
  </node>
</launch>
