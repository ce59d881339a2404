# Paper 2.3 and 3.3, Tables 5 and 7, formula B: the three-point bend test of one formula B
# ribbon (0.45 mm spheres, 50 x 26 mm) on two supports 25 mm apart, loaded at mid-span by a
# blade with a 0.5 mm face.
# With bend_test: the paper's adopted bond (Table 7, test case 4: E 300 MPa, strength 4.5 MPa;
# the paper's simulated peak 1.06 N; ours lands on the beam estimate instead,
# docs/validation/bend.md). With calibrate: the bond strength fitted to Table 5's measured
# mean, 1.13 N within 10 %.
# Keys not given here take the scene defaults (see 'bend_test --print-config' or
# 'calibrate --print-config').
ribbon:
  formula: B
support:
  span: 0.025
blade:
  thickness: 5e-04
