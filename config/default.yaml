# dynobs configuration overrides.
#
# The defaults live in the C++ config structs (the paper's values); this file only overrides
# them, so as shipped it overrides nothing. Uncomment a key to change it. Every key with its
# default, unit and meaning: config/README.md.

stereo:
  # downsample_factor: 1        # [-] match at full resolution: denser cloud, about 4x slower
  # num_disparities: 96         # [px] at the downsampled size; raise for objects nearer the camera
  # matcher: sgm               # [-] our semi-global matcher: both views from one aggregation

filter:
  # max_depth_m: 4.0            # [m] l_d: trust the stereo depth up to here (camera dependent)
  # min_height_m: 0.25          # [m] l_g: raise on uneven floors

classification:
  # velocity_threshold_mps: 0.6  # [m/s] l_NN: raise for a noisier camera (just above its noise)

motion:
  kalman:
    # process_noise: 2.0        # [m^2/s^3] raise for agile targets (runners, bicycles)

cost_grid:
  # width_cells: 600            # [cells] 600 x 0.05 m = 30 m
  # height_cells: 600
  # rolling: on                # follow the robot from the first frame (default auto: once needed)

# num_threads: 4                # [threads] for OpenCV and the pipeline stages
