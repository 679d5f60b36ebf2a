<launch>
  <!-- Site scale (issue 20): the store world (51,200 tags; generate it first with
       src/rfid_sim_reader/scripts/make_worlds.py store), the inventory robot at 1 m/s with 4 antennas,
       `shards` tag mappers (each a share of the tags, its own map file) and tag_map_merger publishing the
       union as /rfid/tag_map, /rfid/tag_cloud (PointCloud2 by uncertainty), /rfid/tag_markers (the tags
       nearest the robot) and the site summary on /diagnostics.
       roslaunch launch/sim_store_mapping.launch [shards:=2] [map_dir:=$PWD/results/store] [rviz:=true]
       On several machines: machines_file:=<file with <machine name="shard0" .../> ...> machine_prefix:=shard -->
  <arg name="shards" default="1"/>
  <arg name="scenario" default="store_inventory"/>
  <arg name="seed" default="1"/>
  <arg name="speed" default="1"/>
  <arg name="model_file" default="$(find rfid_sensor_model)/models/liu_3d_combined.yaml"/>
  <arg name="map_dir" default=""/>  <!-- "": no map files; else map_dir/shard_<i>.yaml (autosave, resume) -->
  <arg name="autosave_period" default=""/>  <!-- "": config/tag_mapper.yaml's (30 s) -->
  <arg name="respawn" default="$(eval map_dir != '')"/>  <!-- a killed shard restarts and resumes its file -->
  <arg name="threads" default=""/>  <!-- "": config/tag_mapper.yaml's (1) -->
  <!-- s: clouds not detected for this long are thinned to dormant/particles (the memory of 50,000 tags).
       30 s at 1 m/s is 30 m of route, beyond any read range of the store's antennas: the robot has passed. -->
  <arg name="dormant_after" default="30"/>
  <!-- rss, phase or rss+phase; phase_model_file: a learned phase residual model (written by map_tags, option learn-phase-model) -->
  <arg name="observation" default=""/>
  <arg name="phase_model_file" default=""/>
  <arg name="zones_file" default="$(find rfid_sim_reader)/worlds/store.zones.yaml"/>
  <arg name="stale_after" default=""/>  <!-- "": config/tag_map_merger.yaml's (600 s) -->
  <arg name="machines_file" default=""/>  <!-- a launch file with the <machine> tags of the shards -->
  <arg name="machine_prefix" default=""/>  <!-- shard i runs on machine "<machine_prefix><i>" -->
  <arg name="rviz" default="false"/>

  <include if="$(eval machines_file != '')" file="$(arg machines_file)"/>
  <include file="$(dirname)/include/sim_clock.xml">
    <arg name="speed" value="$(arg speed)"/>
  </include>
  <include file="$(find rfid_sim_reader)/launch/sim_uhf.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(dirname)/include/tag_mapper_shards.xml">
    <arg name="shards" value="$(arg shards)"/>
    <arg name="model_file" value="$(arg model_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="map_dir" value="$(arg map_dir)"/>
    <arg name="autosave_period" value="$(arg autosave_period)"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="threads" value="$(arg threads)"/>
    <arg name="dormant_after" value="$(arg dormant_after)"/>
    <arg name="observation" value="$(arg observation)"/>
    <arg name="phase_model_file" value="$(arg phase_model_file)"/>
    <arg name="machine_prefix" value="$(arg machine_prefix)"/>
  </include>
  <node pkg="rfid_tag_mapper" type="tag_map_merger" name="tag_map_merger" output="screen">
    <rosparam command="load" file="$(find rfid_tag_mapper)/config/tag_map_merger.yaml"/>
    <param name="shards" value="$(arg shards)"/>
    <param name="zones_file" value="$(arg zones_file)"/>
    <param if="$(eval stale_after != '')" name="stale_after" value="$(arg stale_after)"/>
  </node>
  <include file="$(dirname)/include/paths.xml"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/rviz/store_mapping.rviz"/>
</launch>
