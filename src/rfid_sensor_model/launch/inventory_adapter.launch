<launch>
  <!-- Single reads of a Mercury API driver (std_msgs/String) -> rfid_msgs/Inventory rounds on /rfid/inventory. -->
  <node pkg="rfid_sensor_model" type="inventory_adapter" name="inventory_adapter" output="screen">
    <rosparam file="$(find rfid_sensor_model)/config/inventory_adapter.yaml" />
  </node>
</launch>
