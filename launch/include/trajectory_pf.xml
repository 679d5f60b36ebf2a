<launch>
  <!-- The trajectory particle filter (rfid_trajectory_pf). Its trajectory starts at the first odometry pose, in
       the odometry frame: map_frame defaults to odom_origin, which include/paths.xml anchors in the map at the
       first ground-truth pose, so that rviz draws the estimate where the robot started. -->
  <arg name="model" default="$(find rfid_sensor_model)/models/vorst_corridor_fingerprint.yaml"/>
  <arg name="seed" default="1"/>
  <arg name="particles" default=""/>  <!-- "": config/trajectory_pf.yaml's (1000) -->
  <arg name="map_frame" default="odom_origin"/>
  <!-- "" keeps config/trajectory_pf.yaml's odometry_wait (2 s of stamp time) -->
  <arg name="odometry_wait" default=""/>
  <node pkg="rfid_trajectory_pf" type="rfid_trajectory_pf" name="rfid_trajectory_pf" output="screen">
    <rosparam command="load" file="$(find rfid_trajectory_pf)/config/trajectory_pf.yaml"/>
    <param name="model" value="$(arg model)"/>
    <param name="seed" value="$(arg seed)"/>
    <param if="$(eval particles != '')" name="particles" value="$(arg particles)"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="publish_tf" value="false"/>
    <param if="$(eval odometry_wait != '')" name="odometry_wait" value="$(arg odometry_wait)" type="double"/>
  </node>
</launch>
