<launch>
  <!-- A saved store map in rviz without the simulator: `shards` mappers resume map_dir/shard_<i>.yaml (no
       autosave: the files are only read), tag_map_merger publishes their union, /rfid/tag_cloud and the
       markers of the tags nearest a fixed robot pose (static tf map -> base_link at robot_xy).
       roslaunch launch/store_map_view.launch map_dir:=$PWD/results/store/view [shards:=1] [rviz:=true]
       (map_dir and shards default to $STORE_MAP_DIR / $STORE_SHARDS for launch/screenshots.sh store) -->
  <arg name="rviz" default="true"/>
  <arg name="seed" default="0"/>   <!-- unused; screenshots.sh passes seed and speed to every pipeline -->
  <arg name="speed" default="1"/>
  <arg name="map_dir" default="$(optenv STORE_MAP_DIR)"/>
  <arg name="shards" default="$(optenv STORE_SHARDS 1)"/>
  <arg name="robot_xy" default="40 10"/>  <!-- in aisle 3 -->
  <arg name="marker_nearest" default="40"/>
  <arg name="model_file" default="$(find rfid_sensor_model)/models/liu_3d_combined.yaml"/>
  <arg name="zones_file" default="$(find rfid_sim_reader)/worlds/store.zones.yaml"/>
  <include file="$(dirname)/include/tag_mapper_shards.xml">
    <arg name="shards" value="$(arg shards)"/>
    <arg name="model_file" value="$(arg model_file)"/>
    <arg name="map_dir" value="$(arg map_dir)"/>
    <arg name="autosave_period" value="0.0"/>
  </include>
  <node pkg="rfid_tag_mapper" type="tag_map_merger" name="tag_map_merger" output="screen">
    <rosparam command="load" file="$(find rfid_tag_mapper)/config/tag_map_merger.yaml"/>
    <param name="shards" value="$(arg shards)"/>
    <param name="zones_file" value="$(arg zones_file)"/>
    <param name="marker_nearest" value="$(arg marker_nearest)"/>
  </node>
  <node pkg="tf2_ros" type="static_transform_publisher" name="robot_pose"
        args="$(arg robot_xy) 0 0 0 0 map base_link"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/rviz/store_mapping.rviz"/>
</launch>
