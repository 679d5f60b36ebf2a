<launch>
  <!-- Drawing helpers for runs with ground truth (simulator, simulator bags): tf map -> odom_origin (where
       odometry started, from the first ground-truth pose), /ground_truth/path and /odom_path (raw odometry
       drawn from odom_origin, whoever owns tf map -> odom).
       launch/ is no ROS package, so roslaunch cannot find these scripts by package: each is started through
       launch-prefix with /usr/bin/python3; the placeholder type (rostest's paramtest) is never run: its path
       only arrives as an extra argument, which rospy ignores. -->
  <arg name="truth_topic" default="/ground_truth/odom"/>
  <arg name="odom_topic" default="/odom"/>
  <node pkg="rostest" type="paramtest" name="anchor_odom" output="log"
        launch-prefix="/usr/bin/python3 $(dirname)/../scripts/anchor_odom.py">
    <remap from="ground_truth" to="$(arg truth_topic)"/>
    <remap from="odometry" to="$(arg odom_topic)"/>
  </node>
  <node pkg="rostest" type="paramtest" name="ground_truth_path" output="log"
        launch-prefix="/usr/bin/python3 $(dirname)/../scripts/odometry_path.py">
    <remap from="odometry" to="$(arg truth_topic)"/>
    <remap from="path" to="/ground_truth/path"/>
  </node>
  <node pkg="rostest" type="paramtest" name="odometry_path" output="log"
        launch-prefix="/usr/bin/python3 $(dirname)/../scripts/odometry_path.py">
    <param name="frame_id" value="odom_origin"/>
    <remap from="odometry" to="$(arg odom_topic)"/>
    <remap from="path" to="/odom_path"/>
  </node>
</launch>
