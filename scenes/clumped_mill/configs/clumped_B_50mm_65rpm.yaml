# Paper case (section 2.1, Figs 9-10): formula B, 50 mm ribbons (28 x 14 spheres of 1.8 mm),
# mill at 65 rpm, 50 ribbons at 1 per second, 2.5 m/s downward, zero bar-trough clearance.
# Keys not given here take the scene defaults (see 'clumped_mill --print-config').
ribbon:
  formula: B
  length: 0.0504  # m, 28 spheres of 1.8 mm
mill:
  speed_rpm: 65
