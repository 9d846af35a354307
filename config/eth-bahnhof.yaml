# The ETH BAHNHOF frames (../shared/data/eth-bahnhof-stereo/, made a dataset by
# scripts/eth-dataset.sh): a pedestrian street seen from a hand-pushed platform about 1 m above
# the ground, people from 3 m to about 15 m away. Only the keys that differ from the defaults
# (config/README.md). Run from the repository root, so that the model paths resolve. What it
# gives: docs/people-detector.md, "The whole pipeline on real frames".

detect_people: true
people_detector:            # Yolo-Fastest 1.1 body model, the default backend (darknet)
  model: ../shared/data/yolo-fastest/yolo-fastest-1.1_body.cfg
  weights: ../shared/data/yolo-fastest/yolo-fastest-1.1_body.weights

stereo:
  wls_filter: false         # on these frames the WLS filter (lambda 8000) turns the slanted
                            # ground into fronto-parallel steps, up to 20 % too near (at 7 m:
                            # 5.9-6.2 m instead of 7.0-7.4 m); the ground then rises above l_g
                            # and breaks into clusters. Plain SGBM has no fill-in to mask.

filter:
  max_depth_m: 15.0         # [m] l_d: the people walk up to 15 m away (paper: 5 m indoors);
                            # the 0.40 m baseline keeps 15 m at 6.7 px of disparity (half size)

cost_grid:
  origin_x_m: -2.0          # [m] the camera looks along world x: the 20 m x 20 m grid spans
                            # x in [-2, 18] m ahead and y in [-10, 10] m to the sides
  max_raytrace_range_m: 15.0  # [m] clear static cells up to l_d
  rolling: off              # stays where it is: a 15 m range reaches past the 20 m grid from
                            # the first frame, so the default (auto) would centre it on the
                            # camera at once and waste the 10 m behind it
