%YAML:1.0
---
calibration_time: "2026-01-15 10:00:00"
nframes: 25
image_width: 2048
image_height: 1536
flags: 2
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 2.4567891234567892e+03, 0., 1.0234567890123457e+03, 0.,
       2.4567891234567892e+03, 7.6789012345678896e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -8.1234567890123455e-02, 1.5678901234567891e-02,
       2.3456789012345680e-04, -1.2345678901234567e-04,
       -1.2345678901234567e-03 ]
avg_reprojection_error: 1.2340000000000000e-01
