# Defaults of the rfid_trajectory_pf node (Vorst & Zell trajectory particle filter). Every value here is
# also the default in the code (TrajectoryFilterParams, OdometryMotionParams, OdometryTrackerParams,
# TrajectoryEstimatorParams); the offline twin reads this file with `estimate_trajectory --config` (flags
# override single values).

# Fingerprint model file written by rfid_sensor_model's learn_fingerprint_model (required, no default).
# model: /path/to/fingerprint_model.yaml

particles: 1000            # N, [1, 1e7]
e_min: 8                   # minimal shared keys (tags with tag_jaccard, tag/antenna pairs else) of a candidate, [1, 10000]; paper 5
s_max: 1                   # similarity candidates used per correction, [1, 10000]; paper 1
resample_threshold: 0.05   # resample when N_eff < threshold * N, [0, 1]; paper 5 %
candidate_min_age: 60.0    # s, [0, 1e9]; younger fingerprints are no candidates (they are the last few metres)
candidate_axis_tolerance: 1.5707963267 # rad, (0, pi/2]; candidates only if the heading changed by less than this
                           # from 0 or pi since; pi/2 = every candidate (the paper); pi/4 skips sideways revisits,
                           # which a heading-free model learned in a corridor has hardly seen
similarity: tag_jaccard   # equ (the paper: shared tag/antenna pairs, p(Z = k | d)), jaccard (shared / union of the
                           # two rounds' pairs) or tag_jaccard (the same over tags, any antenna: revisits at any heading)
min_ess_ratio: 0.5         # [0, 1); > 0: a correction is tempered (L^a, a <= 1) so that N_eff keeps at least this
                           # fraction of its value before; 0 = off (the paper's Bayes update)
min_evidence_ratio: 0.0    # [0, 1); > 0: a candidate is skipped when its likelihood averaged over the particles is below
                           # this fraction of the most its similarity ever gets (the model contradicts every particle)
estimate: smoothed         # best (most likely particle, the paper), mean (weighted mean after each step) or smoothed
                           # (weighted mean of the particles' whole trajectories): the published/written trajectory
oblivion_age: 0.0          # s, [0, 1e12]; > 0 forgets older fingerprints (paper's oblivion), 0 = off
seed: 1                    # random seed of the filter, [0, 2^31)
rot_noise_scale: 0.0       # λ (paper Fig. 7): corrupts odometry rotation by N(0, (λ|Δθ|)^2), widens the model, [0, 10]
odometry_wait: 2.0         # s, [0, 1e6]; a round newer odometry never covers is processed this late with the newest pose
max_pending: 1000          # rounds waiting for odometry at most, [1, 1e6]; beyond, the oldest is dropped (queue_overflow)
density_tolerance: 1.5     # factor, 0 (off) or [1, 100]; WARN on /diagnostics (and from estimate_trajectory) once 50 rounds
                           # hold on average more or fewer tag/antenna pairs than the model's training rounds by more than this

motion:                    # odometry motion model, standard deviations per step
  from_model: true         # take the four coefficients below from the model file's odometry_noise (learned from
                           # the training run's odometry against its truth) when it has one
  rot_per_rot: 0.05        # rad per rad turned, [0, 10]; paper 0.05
  rot_per_trans: 0.02      # rad per m driven, [0, 10]; 0.022 fitted on the corridor training run
  trans_per_trans: 0.02    # m per m driven (each axis), [0, 10]; 0.018 fitted on the corridor training run
  trans_per_rot: 0.0       # m per rad turned, [0, 10]
  min_rot_std: 0.0         # rad per step, [0, 1]
  min_trans_std: 0.0       # m per step, [0, 1]

odometry:                  # odometry sanity checks
  max_gap: 1.0             # s without a message that counts as a gap (bridged by interpolation), [1e-3, 1e6]
  max_speed: 3.0           # m/s; faster apparent motion is a jump (re-anchored, adds no motion), [1e-3, 1e3]
  max_turn_rate: 6.0       # rad/s; likewise for heading, [1e-3, 1e3]
  horizon: 60.0            # s of odometry kept for interpolation, [1, 1e9]

antennas: []               # accepted antenna frames; empty = every antenna a round queries

map_frame: map
odom_frame: odom
publish_tf: false          # tf map -> odom from the best particle (off: another localizer may own it)
publish_particles: true    # geometry_msgs/PoseArray of the particles' current poses
path_every: 1              # publish the Path every n-th step (the Path costs O(t) to build), [1, 1e6]

# Time checks of the node (the offline twin reads bags in order and ignores these keys).
time_jump_tolerance: 1.0   # s, [0, 1e6]; odometry stamps or ros::Time::now() going back by more restart the filter
future_tolerance: 5.0      # s, [0, 1e9]; messages stamped more than this after ros::Time::now() are dropped; 0 = off
max_message_age: 0.0       # s, [0, 1e12]; messages stamped more than this before ros::Time::now() are dropped; 0 = off
