<?xml version="1.0"?>
<opencv_storage>
<image_width>80</image_width>
<image_height>64</image_height>
<M1 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    75. 0. 3.9899999999999999e+01 0. 75. 3.117500 000000001e+01 0. 0. 1.</data></M1>
<D1 type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    -8.0000000000000002e-02 2.0000000000000000e-02
    4.0000000000000002e-04 -2.9999999999999997e-04 0.</data></D1>
<M2 type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    7.5437500000000000e+01 0. 3.9237499999999997e+01 0.
    7.5349999999999994e+01 3.1962499999999999e+01 0. 0. 1.</data></M2>
<D2 type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    -7.5999999999999998e-02 1.7999999999999999e-02
    -2.0000000000000001e-04 5.0000000000000001e-04 0.</data></D2>
<R type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    9.9995137544370150e-01 -5.0147836147657115e-03
    -8.4910949556927674e-03 4.9850338862334727e-03
    9.9998137516995256e-01 -3.5211859314441705e-03
    8.5085947960058476e-03 3.4786863192552584e-03 9.9995775038552981e-01</data></R>
<T type_id="opencv-matrix">
  <rows>3</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>
    -5.9999999999999998e-02 2.0000000000000000e-03 0.</data></T>
</opencv_storage>
