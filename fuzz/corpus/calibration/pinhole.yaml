# Rectified pinhole stereo pair (dynobs dataset, see docs/dataset-format.md)
fx: 525.0  # [px]
fy: 525.0  # [px]
cx: 319.5  # [px]
cy: 239.5  # [px]
baseline_m: 0.12  # [m]
width: 640  # [px]
height: 480  # [px]
