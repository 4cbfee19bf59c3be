# 2D-to-3D factors of a plan-view outline, written by `overtake calibrate` (docs/cfd.md).
# Fx = drag_height Fx', Fy = side_height Fy', Mz = yaw_moment_height Mz' + yaw_moment_lever Fy (2D loads per metre of
# height, body axes at the reference point); Mx = -(roll_centre_height - reference height) Fy.
# *_rms: RMS misfit over |yaw| <= fit_range_deg as a fraction of the reference's max |C|.
# curve: the calibrated car-alone coefficients over the apparent-wind yaw angle on that grid.
type: calibration_2d3d
reference: "sedan_3d_yaw.yaml"
fit_range_deg: 15
roll_centre_height: 0.8
grids:
  coarse:
    drag_height: 0.284618
    side_height: 0.163558
    yaw_moment_height: 0.163558
    yaw_moment_lever: 0.939116
    drag_rms: 0.1144
    side_rms: 0.0512
    yaw_moment_rms: 0.0344
    curve:
      - {yaw_deg: -30.0000, drag: 0.396814, side: -0.696154, yaw_moment: -0.227676}
      - {yaw_deg: -20.0000, drag: 0.522712, side: -0.419647, yaw_moment: -0.153436}
      - {yaw_deg: -9.9999, drag: 0.324030, side: -0.335438, yaw_moment: -0.102075}
      - {yaw_deg: -5.0001, drag: 0.338785, side: -0.199231, yaw_moment: -0.057332}
      - {yaw_deg: 0.0000, drag: 0.227937, side: 0.000067, yaw_moment: 0.000024}
      - {yaw_deg: 5.0001, drag: 0.338567, side: 0.199480, yaw_moment: 0.057489}
      - {yaw_deg: 9.9999, drag: 0.323943, side: 0.335615, yaw_moment: 0.102088}
      - {yaw_deg: 15.0000, drag: 0.410744, side: 0.373721, yaw_moment: 0.129023}
      - {yaw_deg: 20.0000, drag: 0.522868, side: 0.419611, yaw_moment: 0.153521}
      - {yaw_deg: 25.0001, drag: 0.500126, side: 0.483198, yaw_moment: 0.174383}
      - {yaw_deg: 30.0000, drag: 0.395007, side: 0.698173, yaw_moment: 0.228099}
  default:
    drag_height: 0.313258
    side_height: 0.128806
    yaw_moment_height: 0.128806
    yaw_moment_lever: 1.060361
    drag_rms: 0.1687
    side_rms: 0.3141
    yaw_moment_rms: 0.2955
    curve:
      - {yaw_deg: -30.0000, drag: 0.473649, side: -0.570924, yaw_moment: -0.167112}
      - {yaw_deg: -20.0000, drag: 0.570588, side: -0.325750, yaw_moment: -0.112715}
      - {yaw_deg: -9.9999, drag: 0.372808, side: -0.211266, yaw_moment: -0.065841}
      - {yaw_deg: -5.0001, drag: 0.289229, side: -0.279781, yaw_moment: -0.082085}
      - {yaw_deg: 0.0000, drag: 0.193857, side: -0.002174, yaw_moment: -0.000423}
      - {yaw_deg: 5.0001, drag: 0.289249, side: 0.279738, yaw_moment: 0.082068}
      - {yaw_deg: 9.9999, drag: 0.372847, side: 0.211261, yaw_moment: 0.065822}
      - {yaw_deg: 15.0000, drag: 0.343955, side: 0.261594, yaw_moment: 0.089724}
      - {yaw_deg: 20.0000, drag: 0.521090, side: 0.346786, yaw_moment: 0.118273}
      - {yaw_deg: 25.0001, drag: 0.473047, side: 0.619976, yaw_moment: 0.181420}
      - {yaw_deg: 30.0000, drag: 0.512484, side: 0.475735, yaw_moment: 0.155874}
  default+relaxation5:
    drag_height: 0.210326
    side_height: 0.142783
    yaw_moment_height: 0.142783
    yaw_moment_lever: 0.307261
    drag_rms: 0.0684
    side_rms: 0.0025
    yaw_moment_rms: 0.0080
    curve:
      - {yaw_deg: -30.0000, drag: 0.228886, side: -0.862927, yaw_moment: -0.197766}
      - {yaw_deg: -20.0000, drag: 0.250366, side: -0.670227, yaw_moment: -0.178729}
      - {yaw_deg: -9.9999, drag: 0.303000, side: -0.349372, yaw_moment: -0.104401}
      - {yaw_deg: -5.0001, drag: 0.320461, side: -0.176240, yaw_moment: -0.053687}
      - {yaw_deg: 0.0000, drag: 0.326926, side: 0.000212, yaw_moment: 0.000065}
      - {yaw_deg: 5.0001, drag: 0.320461, side: 0.176240, yaw_moment: 0.053687}
      - {yaw_deg: 9.9999, drag: 0.303000, side: 0.349372, yaw_moment: 0.104400}
      - {yaw_deg: 15.0000, drag: 0.278571, side: 0.516476, yaw_moment: 0.147885}
      - {yaw_deg: 20.0000, drag: 0.250366, side: 0.670228, yaw_moment: 0.178728}
      - {yaw_deg: 25.0001, drag: 0.231147, side: 0.790014, yaw_moment: 0.193978}
      - {yaw_deg: 30.0000, drag: 0.228890, side: 0.862925, yaw_moment: 0.197763}
  medium:
    drag_height: 0.346158
    side_height: 0.176699
    yaw_moment_height: 0.176699
    yaw_moment_lever: 0.863009
    drag_rms: 0.1106
    side_rms: 0.3975
    yaw_moment_rms: 0.3934
    curve:
      - {yaw_deg: -30.0000, drag: 0.560472, side: -0.583627, yaw_moment: -0.194838}
      - {yaw_deg: -20.0000, drag: 0.580751, side: -0.290038, yaw_moment: -0.119131}
      - {yaw_deg: -9.9999, drag: 0.332793, side: -0.157923, yaw_moment: -0.047951}
      - {yaw_deg: -5.0001, drag: 0.331314, side: -0.282254, yaw_moment: -0.084385}
      - {yaw_deg: 0.0000, drag: 0.225139, side: 0.000520, yaw_moment: -0.000294}
      - {yaw_deg: 5.0001, drag: 0.331235, side: 0.282589, yaw_moment: 0.084414}
      - {yaw_deg: 9.9999, drag: 0.332912, side: 0.158208, yaw_moment: 0.048059}
      - {yaw_deg: 15.0000, drag: 0.412496, side: 0.376227, yaw_moment: 0.122049}
      - {yaw_deg: 20.0000, drag: 0.581245, side: 0.284015, yaw_moment: 0.117800}
      - {yaw_deg: 25.0001, drag: 0.582097, side: 0.454126, yaw_moment: 0.163839}
      - {yaw_deg: 30.0000, drag: 0.557197, side: 0.576879, yaw_moment: 0.192611}
  medium+relaxation3:
    drag_height: 0.238351
    side_height: 0.155021
    yaw_moment_height: 0.155021
    yaw_moment_lever: 0.306515
    drag_rms: 0.0688
    side_rms: 0.0011
    yaw_moment_rms: 0.0168
    curve:
      - {yaw_deg: -30.0000, drag: 0.296549, side: -0.724174, yaw_moment: -0.170138}
      - {yaw_deg: -20.0000, drag: 0.290053, side: -0.599241, yaw_moment: -0.153282}
      - {yaw_deg: -9.9999, drag: 0.302798, side: -0.349622, yaw_moment: -0.103759}
      - {yaw_deg: -5.0001, drag: 0.320606, side: -0.175386, yaw_moment: -0.055004}
      - {yaw_deg: 0.0000, drag: 0.326963, side: 0.000348, yaw_moment: 0.000075}
      - {yaw_deg: 5.0001, drag: 0.320611, side: 0.175604, yaw_moment: 0.054986}
      - {yaw_deg: 9.9999, drag: 0.302798, side: 0.349875, yaw_moment: 0.103735}
      - {yaw_deg: 15.0000, drag: 0.286155, side: 0.504195, yaw_moment: 0.137380}
      - {yaw_deg: 20.0000, drag: 0.290039, side: 0.599623, yaw_moment: 0.153235}
      - {yaw_deg: 25.0001, drag: 0.297380, side: 0.666702, yaw_moment: 0.163662}
      - {yaw_deg: 30.0000, drag: 0.296515, side: 0.724684, yaw_moment: 0.170042}
  medium+relaxation5:
    drag_height: 0.169510
    side_height: 0.144966
    yaw_moment_height: 0.144966
    yaw_moment_lever: 0.319076
    drag_rms: 0.0613
    side_rms: 0.0031
    yaw_moment_rms: 0.0066
    curve:
      - {yaw_deg: -30.0000, drag: 0.230501, side: -0.860071, yaw_moment: -0.210471}
      - {yaw_deg: -20.0000, drag: 0.260857, side: -0.663100, yaw_moment: -0.183685}
      - {yaw_deg: -9.9999, drag: 0.305922, side: -0.349059, yaw_moment: -0.104531}
      - {yaw_deg: -5.0001, drag: 0.319592, side: -0.176301, yaw_moment: -0.053509}
      - {yaw_deg: 0.0000, drag: 0.323921, side: 0.000381, yaw_moment: 0.000040}
      - {yaw_deg: 5.0001, drag: 0.319600, side: 0.176650, yaw_moment: 0.053459}
      - {yaw_deg: 9.9999, drag: 0.305930, side: 0.349444, yaw_moment: 0.104473}
      - {yaw_deg: 15.0000, drag: 0.284459, side: 0.513577, yaw_moment: 0.149319}
      - {yaw_deg: 20.0000, drag: 0.260850, side: 0.663592, yaw_moment: 0.183609}
      - {yaw_deg: 25.0001, drag: 0.241026, side: 0.781043, yaw_moment: 0.203072}
      - {yaw_deg: 30.0000, drag: 0.230484, side: 0.860604, yaw_moment: 0.210372}
  medium+relaxation8:
    drag_height: 0.119389
    side_height: 0.127041
    yaw_moment_height: 0.127041
    yaw_moment_lever: 0.392018
    drag_rms: 0.0568
    side_rms: 0.0035
    yaw_moment_rms: 0.0044
    curve:
      - {yaw_deg: -30.0000, drag: 0.218766, side: -0.905056, yaw_moment: -0.247814}
      - {yaw_deg: -20.0000, drag: 0.268890, side: -0.661707, yaw_moment: -0.193786}
      - {yaw_deg: -9.9999, drag: 0.307812, side: -0.348900, yaw_moment: -0.104713}
      - {yaw_deg: -5.0001, drag: 0.318856, side: -0.176415, yaw_moment: -0.053196}
      - {yaw_deg: 0.0000, drag: 0.322223, side: 0.000434, yaw_moment: 0.000017}
      - {yaw_deg: 5.0001, drag: 0.318867, side: 0.176906, yaw_moment: 0.053113}
      - {yaw_deg: 9.9999, drag: 0.307829, side: 0.349414, yaw_moment: 0.104624}
      - {yaw_deg: 15.0000, drag: 0.290835, side: 0.512283, yaw_moment: 0.152285}
      - {yaw_deg: 20.0000, drag: 0.268905, side: 0.662217, yaw_moment: 0.193691}
      - {yaw_deg: 25.0001, drag: 0.244196, side: 0.795697, yaw_moment: 0.226629}
      - {yaw_deg: 30.0000, drag: 0.218774, side: 0.905558, yaw_moment: 0.247716}
# curves_3d: the car alone in 3D over yaw per 3D grid preset, time-mean body-axis coefficients of
# single-body runs (not fitted; C_Mz on moment_length): the quasi-steady baseline of 3D runs.
curves_3d:
  coarse:
    moment_length: 5
    curve:
      - {yaw_deg: -30.0000, drag: 0.794046, side: -1.498094, yaw_moment: -0.066671, mirrored: true}
      - {yaw_deg: -20.0000, drag: 0.814529, side: -0.911824, yaw_moment: -0.056484, mirrored: true}
      - {yaw_deg: -10.0000, drag: 0.719268, side: -0.441244, yaw_moment: -0.028230}
      - {yaw_deg: 0.0000, drag: 0.655541, side: 0.004258, yaw_moment: -0.000413}
      - {yaw_deg: 10.0000, drag: 0.719195, side: 0.441319, yaw_moment: 0.028251}
      - {yaw_deg: 20.0000, drag: 0.814529, side: 0.911824, yaw_moment: 0.056484}
      - {yaw_deg: 30.0000, drag: 0.794046, side: 1.498094, yaw_moment: 0.066671}
