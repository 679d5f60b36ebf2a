# rfid_floor_localizer: defaults of the node's private parameters (and of `localize_floor --config`).
# Every value here equals the default compiled into the core structs; a test checks that they agree.

# Estimators to run, any of mcpf, qekf, qefir (Heß & Röhrig Algorithms 1-3); each publishes
# /rfid_floor/<name>/pose. `primary` provides tf map -> odom.
estimators: [mcpf, qekf, qefir]
primary: qefir
# Seed of the particle filter's random generator (deterministic runs).
seed: 1

# Floor map YAML (grid definition or explicit tag list, see include/rfid_floor_localizer/FloorMap.h).
# The node requires it; localize_floor takes --floor instead.
floor_map: ""

# Frames. The antenna pose on the robot comes from tf base_frame -> antenna_frame.
antenna_frame: rfid_antenna_floor
base_frame: base_link
odom_frame: odom
map_frame: map

# Detection area of the antenna: a circle of this radius (m), R = 100 mm for the KTS SRR1356 at 15 mm
# (Sect. 5.2); or a polygon in the antenna frame, e.g. [[0.1, 0.1], [-0.1, 0.1], [-0.1, -0.1], [0.1, -0.1]].
detection_radius: 0.1
detection_polygon: []

# Measurement noise R = (tag_placement_sigma² + (latency · speed)²) I (Sect. 4).
latency: 0.02               # s, [0, 1]
tag_placement_sigma: 0.005  # m, [0, 0.1]
# Particle filter only: probability that a poll detects a tag inside the area, (0, 1], and the smallest
# width of the smooth coverage edge, m, (0, 0.1].
detection_probability: 0.95
edge_sigma_min: 0.005

# Mecanum motion noise, Eq. 5: sigma = alpha * |u|, 3 x 4 row-major. Rows sigma_x, sigma_y, sigma_theta;
# columns |dx_R| (m), |dy_R| (m), |dtheta_R| (rad), |dphi_e| (rad). Per odometry sample: these values suit
# 100 Hz odometry at walking speed (about 1.6 cm of spread per metre). Every entry >= 0.
motion_alpha: [0.3, 0.1, 0.05, 0.01,
               0.1, 0.3, 0.05, 0.01,
               0.3, 0.3, 0.1, 0.05]
# Floor on each sigma (m, m, rad), > 0: keeps the covariance positive definite at standstill.
motion_sigma_min: [1.0e-5, 1.0e-5, 1.0e-5]
# Use /odom_coupling_error (cumulative phi_e) for dphi_e; without it dphi_e = 0.
use_coupling_error: true

# MCPF: number of particles [10, 1000000]; resample when N_eff < threshold * N, (0, 1]; likelihood floor
# against outlier reads, [0, 1); weight polls without a tag (Algorithm 1, line 12).
mcpf_particles: 1000
mcpf_resample_threshold: 0.5
mcpf_likelihood_floor: 0.001
mcpf_use_no_tag: true

# QEFIR horizon N in odometry steps, [2, 100000]; N_opt ~ 200 in the paper (Fig. 6).
qefir_horizon: 200
# Length unit (m) in which the QEFIR's G_s = I and R = I hold, (0, 1000]: it weighs position against
# heading in G_s (1 m against 1 rad by default; 0.001 would be the paper's millimetres, worse here).
qefir_length_unit: 1.0

# Global localization: shortest odometry baseline between the first two tags, m, (0, 100]. Along a grid
# line, the baseline from one tag's centre to the next tag's first detection is pitch - R = 0.15 m.
min_baseline: 0.1
# Larger odometry increments per message are jumps and are dropped (m, (0, 100]; rad, (0, pi]).
max_translation_step: 0.5
max_rotation_step: 1.0

# Processing order (node and localize_floor alike): every input waits until the newest odometry stamp is
# reorder_delay s past it, then runs in stamp order (coupling error, then polls, then the odometry of a
# stamp), so that the node gives the offline twin's result whatever order the topics arrive in. Poses come
# out this much later; inputs later than that are dropped (from_past). [0, 10] s.
reorder_delay: 0.1
# Odometry stamped this far before the newest one is a jump back in time (rosbag play --loop, a bag after a
# live run): all estimators are reset and start again from a new global localization. (0, 3600] s.
time_jump_tolerance: 1.0

# Node only. Inputs stamped more than future_tolerance s ahead of the ROS clock are dropped (from_future;
# not checked while the clock is 0, i.e. use_sim_time before the first /clock). [0, 3600] s.
future_tolerance: 0.5
# Publish the MCPF particles (PoseArray, at most every particles_period s of message time, [0, 60], only
# while someone subscribes), tf map -> odom (stamped reorder_delay + transform_tolerance s after its
# odometry step, i.e. transform_tolerance beyond the newest odometry, as amcl does; [0, 10]), and the floor
# tags as markers every marker_period s (0: once, latched; [0, 3600]). The antenna pose comes from tf; after
# antenna_tf_timeout s (wall clock, [0, 600]) without it the antenna is assumed at the robot centre (with a
# warning).
publish_particles: true
particles_period: 0.1
publish_tf: true
transform_tolerance: 0.1
marker_period: 0.0
antenna_tf_timeout: 3.0
