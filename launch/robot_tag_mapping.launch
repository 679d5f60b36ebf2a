<launch>
  <!-- Tag mapping on a real robot: no simulator. Needs a localizer (AMCL: /amcl_pose and tf map -> odom), the
       robot's /odom, and a reader driver publishing rfid_msgs/Inventory rounds (reader_format:=inventory) or,
       through rfid_sensor_model's inventory_adapter, single reads as ThingMagic Mercury API strings on
       std_msgs/String (reader_format:=mercury). The antennas' mounting on the robot comes from here as static
       tf (x along the boresight, REP 103); defaults are the Liu stereo pair looking left.
       roslaunch launch/robot_tag_mapping.launch reader_topic:=/rfid/inventory model_file:=<model.yaml>
       An LLRP reader (Impinj Speedway / R420 / R700, Zebra FX): reader:=llrp host:=<reader IP> (rfid_llrp's
       llrp_reader, antenna ports llrp_antenna_ports for antenna_a_frame / antenna_b_frame). -->
  <arg name="rviz" default="false"/>
  <arg name="model_file" default="$(find rfid_sensor_model)/models/liu_3d_combined.yaml"/>
  <arg name="map_file" default="$(env HOME)/.ros/rfid_tag_map.yaml"/>
  <arg name="seed" default="0"/>
  <!-- localization: amcl (/amcl_pose + /odom, robust to a slow tf map -> odom) or tf (map -> antenna frames) -->
  <arg name="pose_source" default="amcl"/>
  <arg name="amcl_pose_topic" default="/amcl_pose"/>
  <arg name="odom_topic" default="/odom"/>
  <arg name="base_frame" default="base_link"/>
  <arg name="map_frame" default="map"/>  <!-- e.g. odom on a robot without a localizer (pose_source:=tf) -->
  <!-- reader: inventory (rfid_msgs/Inventory on reader_topic) or mercury (std_msgs/String reads on reader_topic) -->
  <arg name="reader_format" default="inventory"/>
  <arg name="reader" default="$(arg reader_format)"/>  <!-- the same choice, plus llrp -->
  <arg name="reader_topic" default="/rfid/inventory"/>
  <!-- antennas: frame names and "x y z yaw pitch roll" (m, rad) in base_frame; antenna_b_frame:="" for one -->
  <arg name="antenna_a_frame" default="rfid_antenna_bottom"/>
  <arg name="antenna_a_pose" default="0.1 0.25 0.35 1.5708 0 0"/>
  <arg name="antenna_b_frame" default="rfid_antenna_top"/>
  <arg name="antenna_b_pose" default="0.1 0.25 1.45 1.5708 0 0"/>
  <!-- adapter (reader_format:=mercury) -->
  <arg name="adapter_window" default=""/>  <!-- s: reads within one window form one round; "": config/inventory_adapter.yaml's (0.5) -->
  <arg name="adapter_antenna_frames" default="[$(arg antenna_a_frame)]"/>  <!-- by the string's antenna index -->

  <!-- llrp (reader:=llrp): rfid_llrp's driver on the reader at host:llrp_port -->
  <arg name="host" default=""/>
  <arg name="llrp_port" default=""/>  <!-- "": config/llrp_reader.yaml's (5084) -->
  <arg name="llrp_antenna_ports" default="[1, 2]"/>  <!-- reader ports of antenna_a_frame, antenna_b_frame -->
  <arg name="llrp_tx_power" default=""/>          <!-- dBm; 0: the reader's highest; "": the config's (0) -->
  <arg name="llrp_round_duration" default=""/>    <!-- s per round (one AISpec over both antennas); "": the config's (0.5) -->
  <arg name="llrp_impinj_extensions" default="auto"/>

  <arg name="check" value="$(eval reader in ['inventory', 'mercury', 'llrp'] or arg('reader_must_be_inventory_mercury_or_llrp'))"/>
  <arg name="check_host" value="$(eval reader != 'llrp' or host != '' or arg('reader_llrp_needs_host'))"/>

  <node pkg="tf2_ros" type="static_transform_publisher" name="antenna_a_tf"
        args="$(arg antenna_a_pose) $(arg base_frame) $(arg antenna_a_frame)"/>
  <node if="$(eval antenna_b_frame != '')" pkg="tf2_ros" type="static_transform_publisher" name="antenna_b_tf"
        args="$(arg antenna_b_pose) $(arg base_frame) $(arg antenna_b_frame)"/>

  <!-- Mercury API strings -> rfid_msgs/Inventory rounds on /rfid/inventory (rfid_sensor_model's adapter, its
       defaults from config/inventory_adapter.yaml; rounds by a time window, antenna by the string's index). -->
  <group if="$(eval reader == 'mercury')">
    <node pkg="rfid_sensor_model" type="inventory_adapter" name="inventory_adapter" output="screen">
      <rosparam command="load" file="$(find rfid_sensor_model)/config/inventory_adapter.yaml"/>
      <param name="input_topic" value="$(arg reader_topic)"/>
      <param name="output_topic" value="/rfid/inventory"/>
      <param name="base_frame" value="$(arg base_frame)"/>
      <param if="$(eval adapter_window != '')" name="window" value="$(arg adapter_window)"/>
      <rosparam param="antenna_frames" subst_value="true">$(arg adapter_antenna_frames)</rosparam>
    </node>
  </group>

  <include if="$(eval reader == 'llrp')" file="$(dirname)/include/llrp_reader.xml">
    <arg name="host" value="$(arg host)"/>
    <arg name="port" value="$(arg llrp_port)"/>
    <arg name="antenna_ports" value="$(arg llrp_antenna_ports)"/>
    <arg name="antenna_frames" value="$(eval '[' + antenna_a_frame + (', ' + antenna_b_frame if antenna_b_frame != '' else '') + ']')"/>
    <arg name="tx_power" value="$(arg llrp_tx_power)"/>
    <arg name="round_duration" value="$(arg llrp_round_duration)"/>
    <arg name="impinj_extensions" value="$(arg llrp_impinj_extensions)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
  </include>

  <include file="$(dirname)/include/tag_mapper.xml">
    <arg name="model_file" value="$(arg model_file)"/>
    <arg name="map_file" value="$(arg map_file)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="pose_source" value="$(arg pose_source)"/>
    <arg name="amcl_pose_topic" value="$(arg amcl_pose_topic)"/>
    <arg name="odom_topic" value="$(arg odom_topic)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
    <arg name="map_frame" value="$(arg map_frame)"/>
    <arg name="inventory_topic" value="$(eval '/rfid/inventory' if reader in ['mercury', 'llrp'] else reader_topic)"/>
  </include>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/rviz/tag_mapping.rviz"/>
</launch>
