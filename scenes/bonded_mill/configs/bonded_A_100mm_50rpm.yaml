# Paper Table 4, case 3 (section 2.4, Table 8): formula A (0.9 mm spheres, 20 mm wide), 100 mm ribbons, mill at
# 50 rpm with a 1 mm bar-trough gap, eight ribbons released one at a time, inclined 30 deg.
# The bond is the paper's calibrated one for the formula (Tables 6, 7); to use the one
# 'calibrate' found, add --config calibrated_bond.yaml after this file.
# Keys not given here take the scene defaults (see 'bonded_mill --print-config').
ribbon:
  formula: A
  length: 0.1
mill:
  speed_rpm: 50
