<launch>
  <!-- Replays a bag into one estimator: rosbag play (with clock) with /use_sim_time true, so the node sees the
       recorded header stamps exactly as the offline twin (map_tags, estimate_trajectory, localize_floor) does.
       roslaunch launch/replay.launch bag:=<file.bag> pipeline:=tag_mapping|trajectory|floor [rviz:=true]
         [rate:=1] [delay:=2] [seed:=] [paths:=true] [loop:=false]
       (paths: draw /ground_truth/odom and raw odometry; loop: rosbag play -l, time jumps back at each restart
       and the estimator resets with a warning) -->
  <arg name="bag"/>
  <arg name="pipeline"/>
  <arg name="rviz" default="false"/>
  <arg name="rate" default="1.0"/>
  <arg name="delay" default="2.0"/>
  <arg name="start" default="0.0"/>
  <arg name="required" default="false"/>
  <arg name="paths" default="true"/>
  <arg name="loop" default="false"/>
  <!-- "" = every topic; otherwise play only these (space-separated) and wait until each has a subscriber, so
       that a node still starting misses nothing (replay_agreement.test) -->
  <arg name="topics" default=""/>
  <arg name="tf_wait" default=""/>  <!-- tag_mapping: "" = config/tag_mapper.yaml's 0.5 s -->
  <arg name="amcl_latency" default=""/>  <!-- tag_mapping: "" = config/tag_mapper.yaml's 0 s -->
  <!-- estimator settings (defaults as in the sim launch files and the offline twins' defaults) -->
  <arg name="model_file" default="$(find rfid_sensor_model)/models/liu_3d_combined.yaml"/>
  <arg name="pose_source" default="tf"/>
  <arg name="compact" default="true"/>
  <arg name="map_file" default=""/>
  <arg name="fingerprint_model" default="$(find rfid_sensor_model)/models/vorst_corridor_fingerprint.yaml"/>
  <arg name="particles" default=""/>  <!-- trajectory: "" = the config's 1000 -->
  <arg name="floor_map" default="$(find rfid_floor_localizer)/config/navifloor_floor.yaml"/>
  <arg name="odometry_wait" default=""/>  <!-- trajectory: "" = the config's 2 s -->
  <arg name="reorder_delay" default=""/>  <!-- floor: "" = the config's 0.1 s -->
  <arg name="seed" default="$(eval 0 if pipeline == 'tag_mapping' else 1)"/>

  <!-- An unknown pipeline stops roslaunch with this argument's name in the error. -->
  <arg name="check" value="$(eval pipeline in ['tag_mapping', 'trajectory', 'floor'] or arg('pipeline_must_be_tag_mapping_trajectory_or_floor'))"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="player" output="screen" required="$(arg required)"
        args="$(eval '--clock -q -d %s -r %s -s %s %s%s%s' % (delay, rate, start, '-l ' if str(loop).lower() in ('true', '1') else '', '--wait-for-subscribers ' if topics else '', bag) + (' --topics ' + topics if topics else ''))"/>

  <include if="$(eval pipeline == 'tag_mapping')" file="$(dirname)/include/tag_mapper.xml">
    <arg name="model_file" value="$(arg model_file)"/>
    <arg name="pose_source" value="$(arg pose_source)"/>
    <arg name="compact" value="$(arg compact)"/>
    <arg name="map_file" value="$(arg map_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="tf_wait" value="$(arg tf_wait)"/>
    <arg name="amcl_latency" value="$(arg amcl_latency)"/>
  </include>
  <include if="$(eval pipeline == 'trajectory')" file="$(dirname)/include/trajectory_pf.xml">
    <arg name="model" value="$(arg fingerprint_model)"/>
    <arg name="particles" value="$(arg particles)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="odometry_wait" value="$(arg odometry_wait)"/>
  </include>
  <include if="$(eval pipeline == 'floor')" file="$(dirname)/include/floor_localizer.xml">
    <arg name="floor_map" value="$(arg floor_map)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="reorder_delay" value="$(arg reorder_delay)"/>
  </include>
  <include if="$(arg paths)" file="$(dirname)/include/paths.xml"/>
  <include if="$(eval pipeline == 'floor')" file="$(dirname)/include/floor_paths.xml"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/rviz/$(arg pipeline).rviz"/>
</launch>
