# mbot_slam settings for logs that keep every lidar sample (drive_maze_full_rays: ~1143 rays per
# scan instead of ~286). Four times the rays put four times the evidence on each new wall per
# scan, so a wall became an obstacle for the sensor model after two scans, before the filter had
# settled; a higher occupancy threshold for the sensor model restores the default's pace.
slam:
  sensor:
    occupied_threshold: 60
