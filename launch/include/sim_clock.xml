<launch>
  <!-- speed != 1: simulated time (/use_sim_time) from scripts/sim_clock.py, speed times faster than the wall
       clock (see include/paths.xml for why scripts are started through launch-prefix). -->
  <arg name="speed" default="1"/>
  <group if="$(eval float(speed) != 1.0)">
    <param name="/use_sim_time" value="true"/>
    <node pkg="rostest" type="paramtest" name="sim_clock" output="log"
          launch-prefix="/usr/bin/python3 $(dirname)/../scripts/sim_clock.py">
      <param name="speed" value="$(arg speed)"/>
    </node>
  </group>
</launch>
