<launch>
  <!-- Shard mappers index .. shards-1 (this file includes itself for the next index): rfid_tag_mapper with
       shard_count = shards, shard_index = index, each publishing on rfid/shard_<index>/ (tag_map, tag_markers,
       tag_particles) for tag_map_merger, each with its own map file map_dir/shard_<index>.yaml (autosave +
       resume) and, with machine_prefix, on machine "<machine_prefix><index>" (declared by machines_file). -->
  <arg name="index" default="0"/>
  <arg name="shards" default="1"/>
  <arg name="model_file"/>
  <arg name="seed" default="0"/>
  <arg name="map_dir" default=""/>
  <arg name="autosave_period" default=""/>  <!-- "": the config's -->
  <arg name="respawn" default="false"/>
  <arg name="threads" default=""/>  <!-- "": the config's -->
  <arg name="dormant_after" default=""/>  <!-- "": the config's (0: never) -->
  <arg name="observation" default=""/>  <!-- "": the config's (rss) -->
  <arg name="phase_model_file" default=""/>  <!-- "": the config's (none: constant phase/noise) -->
  <arg name="machine_prefix" default=""/>
  <arg name="map_file" value="$(eval '' if map_dir == '' else map_dir + '/shard_' + str(index) + '.yaml')"/>
  <arg name="node_name" value="rfid_tag_mapper_shard_$(arg index)"/>

  <group if="$(eval machine_prefix == '')">
    <node pkg="rfid_tag_mapper" type="rfid_tag_mapper" name="$(arg node_name)" output="screen" respawn="$(arg respawn)">
      <rosparam command="load" file="$(find rfid_tag_mapper)/config/tag_mapper.yaml"/>
      <rosparam param="particle_tags">[]</rosparam>
      <param name="model_file" value="$(arg model_file)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="shard_count" value="$(arg shards)"/>
      <param name="shard_index" value="$(arg index)"/>
      <param name="map_file" value="$(arg map_file)"/>
      <param if="$(eval autosave_period != '')" name="autosave_period" value="$(arg autosave_period)"/>
      <param if="$(eval threads != '')" name="threads" value="$(arg threads)"/>
      <param if="$(eval dormant_after != '')" name="dormant/after" value="$(arg dormant_after)"/>
      <param if="$(eval observation != '')" name="observation" value="$(arg observation)"/>
      <param if="$(eval phase_model_file != '')" name="phase/model_file" value="$(arg phase_model_file)"/>
      <remap from="rfid/tag_map" to="rfid/shard_$(arg index)/tag_map"/>
      <remap from="rfid/tag_markers" to="rfid/shard_$(arg index)/tag_markers"/>
      <remap from="rfid/tag_particles" to="rfid/shard_$(arg index)/tag_particles"/>
    </node>
  </group>
  <group unless="$(eval machine_prefix == '')">
    <node machine="$(arg machine_prefix)$(arg index)" pkg="rfid_tag_mapper" type="rfid_tag_mapper"
          name="$(arg node_name)" output="screen" respawn="$(arg respawn)">
      <rosparam command="load" file="$(find rfid_tag_mapper)/config/tag_mapper.yaml"/>
      <rosparam param="particle_tags">[]</rosparam>
      <param name="model_file" value="$(arg model_file)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="shard_count" value="$(arg shards)"/>
      <param name="shard_index" value="$(arg index)"/>
      <param name="map_file" value="$(arg map_file)"/>
      <param if="$(eval autosave_period != '')" name="autosave_period" value="$(arg autosave_period)"/>
      <param if="$(eval threads != '')" name="threads" value="$(arg threads)"/>
      <param if="$(eval dormant_after != '')" name="dormant/after" value="$(arg dormant_after)"/>
      <param if="$(eval observation != '')" name="observation" value="$(arg observation)"/>
      <param if="$(eval phase_model_file != '')" name="phase/model_file" value="$(arg phase_model_file)"/>
      <remap from="rfid/tag_map" to="rfid/shard_$(arg index)/tag_map"/>
      <remap from="rfid/tag_markers" to="rfid/shard_$(arg index)/tag_markers"/>
      <remap from="rfid/tag_particles" to="rfid/shard_$(arg index)/tag_particles"/>
    </node>
  </group>

  <include if="$(eval int(index) + 1 &lt; int(shards))" file="$(dirname)/tag_mapper_shards.xml">
    <arg name="index" value="$(eval int(index) + 1)"/>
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
</launch>
