{fx: 400, fy: 400, cx: 200, cy: 150, baseline_m: 0.1, width: 400, height: 300, T_body_camera: [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}
