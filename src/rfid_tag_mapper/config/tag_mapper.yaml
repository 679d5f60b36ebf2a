# Parameters of the rfid_tag_mapper node (private namespace) and of its offline twin map_tags (--config, or
# each key as a flag: --kld.delta 0.02). Every value here is the default both use when the parameter is not
# set, and each comment starts with the allowed range: both are those of the parameter table in the core
# (src/TagMapperParameters.cpp; test_tag_mapper_parameters.cpp fails if this file disagrees with it). A bad
# value stops the node (or map_tags) with the parameter's name and its range.

# --- inputs ---------------------------------------------------------------------------------------------
model_file: ""            # REQUIRED: antenna model YAML written by learn_antenna_model (rfid_sensor_model)
map_frame: map            # frame of the map and of the published estimates
pose_source: tf           # tf: tf map -> <antenna frame> at each read's stamp; amcl: /amcl_pose + /odom
base_frame: base_link     # robot frame (pose_source amcl: static tf base_frame -> antenna frames)
tf_wait: 0.5              # [0, 10] s: an inventory waits at most this long for its poses to arrive
amcl_latency: 0.0         # [0, 10] s, pose_source amcl: a round waits until odometry is this far past its stamp, so
                          # that an AMCL update stamped before it but arriving later (AMCL's processing) is used
queue_size: 200           # [1, 1000000] rounds waiting for the filters; when full the oldest is dropped (queue_overflow)
max_future: 5.0           # [0, 3600] s: rounds (reads) stamped more than this ahead of the clock are dropped
max_age: 60.0             # [0, 110] s: rounds (reads) older than this are dropped (0 = off; the tf buffer keeps 120 s)
time_jump_tolerance: 1.0  # [0, 3600] s: the clock or the stamps going back by more than this is a jump (reset)
stalled_clock_wait: 1.0   # [0.05, 60] s (wall): a clock standing still this long (bag ended, paused, sim time 0)
                          # ends the wait for poses: the waiting rounds are processed
antennas: []              # antenna frames to use; [] = every antenna (e.g. [rfid_antenna_top] for one)
rss_min: -100.0           # [-200, 50] dBm: reads with RSS outside [rss_min, rss_max] are counted and skipped
rss_max: 0.0              # [-200, 50] dBm, above rss_min

# --- the per-tag particle filter (Liu et al. Sect. III) -------------------------------------------------
dims: "3"                 # "3": 3D filter; "2": fixed height (the paper's 2D baseline)
particles: 13000          # [1, 10000000] particles of a new tag (1000 when dims is "2" and particles is not set)
z_min: 0.0                # [-100, 100] m: height range of a new 3D tag
z_max: 3.0                # [-100, 100] m, at least z_min
z_levels: 0               # [0, 1000], not 1: 0: continuous heights; n >= 2: n equally spaced heights in z_min..z_max
fixed_height: 1.0         # [-100, 100] m: height of every particle in 2D
init_range: 0.0           # [0, 1000] m: x/y radius of a new tag around the antenna; 0 = the model's maximum range
collapse_detections: 3    # [1, 1000] detections in a row that contradict every particle -> re-initialise the tag
negative_information: true  # Sect. VI: non-detections of the round's other antennas, only if one detected
likelihood_exponent: 1.0  # [0.001, 1]: scales every log-likelihood; 1 = the paper's Bayes update, < 1 tempers it
min_update_distance: 0.0  # [0, 100] m: an antenna updates a tag again only after moving more than this; 0 = every round

# --- the observation model: correlated reads (doc/CALIBRATION.md) ----------------------------------------
update: decorrelated      # decorrelated: a (tag, antenna) pair's reads over one stretch of travel count as one
                          # observation, shared by the round's reads; paper: every read independent (Eq. 3)
decorrelation_length: 2.0 # [0.001, 100] m: antenna travel per independent observation (decorrelated update)
decorrelation_angle: 0.5  # [0.001, 10] rad: antenna turn per independent observation (decorrelated update)
spread_floor: 6.0         # [0, 10]: published sd floor per axis, times the model's cell edge / sqrt(12) (decorrelated;
                          # 6 x 0.25 m cells = 0.43 m); decorrelation_length and spread_floor: doc/CALIBRATION.md

# --- phase (issue 16; README "Phase") ------------------------------------------------------------------
observation: rss          # rss: the antenna model (detection rate, RSS, non-detections); phase: phase differences
                          # of read pairs only; rss+phase: both (RSS coarse, phase fine)
odom_frame: odom          # phase baselines from the odometry motion between two reads ("" = the map poses)
phase:
  period: 2pi             # the reported phase is modulo this (pi: readers with the pi ambiguity, ThingMagic)
  max_baseline_time: 1.2  # [0.001, 60] s: reads of one tag, antenna and channel further apart are not paired
  min_baseline: 0.05      # [0, 10] m: antenna travel a pair needs (shorter ones tell little, mostly jitter)
  noise: 0.1              # [0, 3] rad: phase noise per read (sd)
  position_sd: 0.05       # [0, 10] m: absolute antenna position error (sd): a common shift of both reads
  baseline_sd: 0.02       # [0, 1] m/m: error of the old antenna position relative to the new (odometry)
  outlier_probability: 0.05  # [0, 0.99]: uniform share of the robust von Mises mixture
  weight: 1.0             # [1e-06, 1]: the pairs of one (antenna, channel) in one round share this (tempering)
  spread_floor: 0.05      # [0, 10] m: published sd floor per axis in the phase modes (replaces spread_floor)
  resample_ess: 0.5       # [0, 1]: resample when the effective sample size falls below this share (0 = never)
  roughening: 6.0         # [0, 10]: jitter of the resampled copies, times the cloud's sd * N^(-1/d); weight,
                          # spread_floor, roughening: chosen on held-out bags (doc/PHASE.md)
  gate_sd: 0.0            # [0, 100] m: rss+phase applies phase once the cloud's largest sd is at most this; 0 = always

# --- moved tags ---------------------------------------------------------------------------------------
moved:
  after: 3.0              # [0, 1e+06] observations in a row (stretches; paper: reads) with p(d | estimate) < p_detect -> moved; 0 = off
  p_detect: 0.01          # [0, 0.99]
  min_detections: 30      # [1, 1000000]: only tags with at least this many detections (mapped ones)
  max_std: 1.0            # [0.001, 100] m: only tags whose largest sd is at most this

# --- KLD-sampling (Sect. V; paper values) ---------------------------------------------------------------
kld:
  enabled: true
  delta: 0.01             # [1e-09, 0.5]: 1 - delta = probability that the KL error stays below epsilon
  epsilon: 0.01           # [1e-06, 1]: KL error bound
  bin_size: 0.5           # [0.01, 100] m: edge of the cubic bins
  k_min: 1000             # [1, 10000000]: never keep fewer particles
  n_max: 300000           # [1, 100000000]: never draw more

# --- compact Gaussians for converged tags (memory grows with the uncertain tags only) -------------------
compact:
  enabled: true
  converge_std: 0.15        # [0.001, 10] m: largest standard deviation of a converged tag
  min_detections: 30        # [1, 1000000] detections before a tag may converge
  disagree_p_detect: 0.05   # [0, 0.99]: a detection with p(d | mean) below this disagrees with the Gaussian
  expand_after: 2           # [1, 1000] disagreeing detections in a row -> particles again
  expand_particles: 3000    # [1, 10000000]
  expand_inflation: 3.0     # [1, 100]: the re-expanded cloud is this many times wider than the Gaussian

# --- scale -------------------------------------------------------------------------------------------
shard_count: 1            # [1, 100000] mappers sharing a site
shard_index: 0            # [0, 99999], below shard_count: this one keeps the tags with fnv1a64(EPC) % shard_count == shard_index
threads: 1                # [1, 64] worker threads (tags are split by EPC hash; results do not depend on it)
batch_rounds: 1           # [1, 100000] rounds queued before the workers run (results do not depend on it; 1 = at once)
seed: 0                   # [0, 2147483647]

# --- outputs (node only; map_tags checks them and writes --out) ---------------------------------------
publish_rate: 1.0         # [0.01, 100] Hz: /rfid/tag_map (latched), /rfid/tag_markers, /rfid/tag_particles
particle_tags: ["*"]      # tags whose particles go to /rfid/tag_particles; ["*"] = all, [] = none
particles_max_points: 50000  # [0, 10000000]
marker_sigma: 2.0         # [0.1, 10]: covariance ellipsoids span +- this many standard deviations
map_file: ""              # autosave / resume file ("" = off); also the default of the save/load services
autosave_period: 30.0     # [0, 86400] s of wall time (0 = off); also a final save at shutdown when on
resume: true              # load map_file at start if it exists
diagnostics_period: 1.0   # [0.05, 60] s of wall time between /diagnostics updates
