%YAML:1.0
---%YAML:1.0
=---
image_width: 7
image_width: 8