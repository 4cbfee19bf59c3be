# 2D-to-3D factors of a plan-view outline, written by `overtake calibrate` (docs/cfd.md).
# Fx = drag_height Fx', Fy = side_height Fy', Mz = yaw_moment_height Mz' + yaw_moment_lever Fy (2D loads per metre of
# height, body axes at the reference point); Mx = -(roll_centre_height - reference height) Fy.
# *_rms: RMS misfit over |yaw| <= fit_range_deg as a fraction of the reference's max |C|.
# curve: the calibrated car-alone coefficients over the apparent-wind yaw angle on that grid.
type: calibration_2d3d
reference: "van_3d_yaw.yaml"
fit_range_deg: 15
roll_centre_height: 0.8
grids:
  medium+relaxation5:
    drag_height: 0.278497
    side_height: 0.268873
    yaw_moment_height: 0.268873
    yaw_moment_lever: -0.040334
    drag_rms: 0.0414
    side_rms: 0.0034
    yaw_moment_rms: 0.0140
    curve:
      - {yaw_deg: -30.0000, drag: 0.262906, side: -1.206949, yaw_moment: -0.149471}
      - {yaw_deg: -20.0000, drag: 0.306287, side: -0.938000, yaw_moment: -0.142456}
      - {yaw_deg: -9.9999, drag: 0.359268, side: -0.498847, yaw_moment: -0.089079}
      - {yaw_deg: -5.0001, drag: 0.373969, side: -0.252464, yaw_moment: -0.046766}
      - {yaw_deg: 0.0000, drag: 0.378285, side: 0.000283, yaw_moment: 0.000084}
      - {yaw_deg: 5.0001, drag: 0.373967, side: 0.252338, yaw_moment: 0.046800}
      - {yaw_deg: 9.9999, drag: 0.359264, side: 0.498716, yaw_moment: 0.089115}
      - {yaw_deg: 15.0000, drag: 0.336197, side: 0.731490, yaw_moment: 0.122245}
      - {yaw_deg: 20.0000, drag: 0.306281, side: 0.937843, yaw_moment: 0.142501}
      - {yaw_deg: 25.0001, drag: 0.279561, side: 1.100017, yaw_moment: 0.150499}
      - {yaw_deg: 30.0000, drag: 0.262910, side: 1.206749, yaw_moment: 0.149531}
# curves_3d: the car alone in 3D over yaw per 3D grid preset, time-mean body-axis coefficients of
# single-body runs (not fitted; C_Mz on moment_length): the quasi-steady baseline of 3D runs.
curves_3d:
  coarse:
    moment_length: 4.97
    curve:
      - {yaw_deg: -30.0000, drag: 0.967608, side: -1.737535, yaw_moment: -0.058459, mirrored: true}
      - {yaw_deg: -20.0000, drag: 1.024201, side: -1.112051, yaw_moment: -0.019885, mirrored: true}
      - {yaw_deg: -10.0000, drag: 0.909020, side: -0.500690, yaw_moment: 0.008228, mirrored: true}
      - {yaw_deg: 0.0000, drag: 0.787665, side: -0.002250, yaw_moment: -0.000640}
      - {yaw_deg: 10.0000, drag: 0.909020, side: 0.500690, yaw_moment: -0.008228}
      - {yaw_deg: 20.0000, drag: 1.024201, side: 1.112051, yaw_moment: 0.019885}
      - {yaw_deg: 30.0000, drag: 0.967608, side: 1.737535, yaw_moment: 0.058459}
