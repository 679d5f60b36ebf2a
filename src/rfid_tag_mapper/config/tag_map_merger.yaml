# Parameters of the tag_map_merger node (private namespace): the union of N shard mappers' maps. Every
# value here is the default the node uses when the parameter is not set; ranges are checked at start-up.
shards: 1                 # [1, 1000]: shard mappers (rfid_tag_mapper with shard_count = shards, shard_index i)
shard_topic: "rfid/shard_{i}/tag_map"  # topic of shard i's map ({i} = the index; required when shards > 1)
map_frame: map            # frame of the merged map (shard maps in another frame are counted: frame_mismatches)
publish_rate: 1.0         # Hz (wall), [0.01, 100]: rfid/tag_map, rfid/tag_cloud, rfid/tag_markers
zones_file: ""            # zones YAML (zones: [{name, min: [x, y, z], max: [x, y, z]}]) for tags per zone; "" = none
stale_after: 600.0        # s, [0, 1e9]: the summary counts tags not detected for longer than this
marker_frame: base_link   # markers are drawn for the tags nearest this frame (the robot)
marker_nearest: 200       # [0, 1e5]: tags nearest marker_frame that get a sphere, an ellipsoid and a label
marker_epcs: []           # EPCs that always get markers (a selection)
marker_sigma: 2.0         # [0.1, 10]: covariance ellipsoids span +- this many standard deviations
cloud_sd_good: 0.5        # m, [0, 100]: tag cloud colour green at sd_xy <= this
cloud_sd_bad: 1.5         # m, (cloud_sd_good, 1000]: red at sd_xy >= this (yellow half way)
diagnostics_period: 1.0   # s (wall), [0.05, 60]: between /diagnostics updates (the site summary)
