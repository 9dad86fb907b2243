%YAML:1.0
  K: !!opencv-matrix
    rows: 1
<!--
 cols: 1
