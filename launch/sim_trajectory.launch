<launch>
  <!-- Vorst & Zell trajectory estimation on the simulator: the robot follows a test loop in the office world,
       the trajectory filter sees only /odom and /rfid/inventory (4 antennas at +-45 deg) and publishes
       /rfid/trajectory (Path), /rfid/trajectory_pose, /rfid/trajectory_particles. The simulator's AMCL stand-in
       keeps running (it places the robot in rviz); the filter never reads it.
       roslaunch launch/sim_trajectory.launch [rviz:=true] [scenario:=vorst_office_loop01] [seed:=1] [speed:=1] -->
  <arg name="rviz" default="false"/>
  <arg name="speed" default="1"/>  <!-- > 1: simulated time running this many times faster than real time -->
  <arg name="scenario" default="vorst_office_loop01"/>
  <arg name="world" default=""/>
  <arg name="seed" default="1"/>
  <arg name="model" default="$(find rfid_sensor_model)/models/vorst_corridor_fingerprint.yaml"/>
  <arg name="particles" default=""/>  <!-- "": config/trajectory_pf.yaml's (1000) -->

  <include file="$(dirname)/include/sim_clock.xml">
    <arg name="speed" value="$(arg speed)"/>
  </include>
  <include file="$(find rfid_sim_reader)/launch/sim_uhf.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <include file="$(dirname)/include/trajectory_pf.xml">
    <arg name="model" value="$(arg model)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="particles" value="$(arg particles)"/>
  </include>
  <include file="$(dirname)/include/paths.xml"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/rviz/trajectory.rviz"/>
</launch>
