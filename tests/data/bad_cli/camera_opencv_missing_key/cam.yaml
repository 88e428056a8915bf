%YAML:1.0
---
image_width: 2048
image_height: 1536
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 2000., 0., 1000., 0., 2000., 700., 0., 0., 1. ]
