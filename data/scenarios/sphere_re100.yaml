# Laminar flow past a sphere at Re = U D / nu = 1 * 1 / 0.01 = 100 (steady, axisymmetric wake):
# the 3D solver's validation case. References: C_D = 1.09 (Mittal 1999), 1.08-1.087 (Johnson &
# Patel 1999; Fornberg 1988: 1.085); the correlation of Clift, Grace & Weber (1978) gives 1.088.
# Grids (cfd.grid): coarse 8, medium 12, default 16, fine 24 cells per diameter near the sphere.
kind: single_body
name: sphere_re100
description: Fixed sphere, Re = 100, laminar, 3D

time:
  # Default grid: 16 cells per diameter; Courant number about 1.5 U dt / h = 0.48.
  step: 0.02
  duration: 30.0

air:
  density: 1.0
  kinematic_viscosity: 0.01

cfd:
  dimension: 3
  grid: default
  turbulence: laminar
  ground: none

body:
  geometry: ../geometry/sphere_d1.stl   # Surface::sphere(1, 3): 1280 triangles
  reference_length: 1.0      # diameter [m]
  reference_area: 0.7853982  # frontal area pi D^2 / 4 [m^2]

stream:
  speed: 1.0
  direction_deg: 0.0

motion: {type: fixed}
