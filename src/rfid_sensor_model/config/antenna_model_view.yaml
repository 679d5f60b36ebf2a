# Defaults of antenna_model_view (private parameters).
model: ""                      # path of an antenna model file (required), e.g. $(find rfid_sensor_model)/models/liu_3d_combined.yaml
frame_id: rfid_antenna_top     # tf frame the cloud is drawn in (the antenna the model describes)
min_probability: 0.05          # cells with p(d) below this are not drawn, in [0, 1]
topic: antenna_model           # sensor_msgs/PointCloud2, latched
