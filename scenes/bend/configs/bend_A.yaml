# Paper 2.3 and 3.3, Tables 5 and 6, formula A: the three-point bend test of one formula A
# ribbon (0.9 mm spheres, 50 x 20 mm) on two supports 25 mm apart, loaded at mid-span by a
# blade with a 0.5 mm face.
# With bend_test: the paper's adopted bond (Table 6, test case 9: E 60 MPa, strength 2.9 MPa;
# the paper's simulated peak 2.98 N, Fig. 11). With calibrate: the bond strength fitted to
# Table 5's measured mean, 2.85 N within 10 %.
# Keys not given here take the scene defaults (see 'bend_test --print-config' or
# 'calibrate --print-config').
ribbon:
  formula: A
support:
  span: 0.025
blade:
  thickness: 5e-04
