# Paper case (section 2.1, Figs 9-10): formula B, 100 mm ribbons (56 x 14 spheres of 1.8 mm),
# mill at 65 rpm, 50 ribbons at 1 per second, 2.5 m/s downward, zero bar-trough clearance.
# Keys not given here take the scene defaults (see 'clumped_mill --print-config').
ribbon:
  formula: B
  length: 0.1008  # m, 56 spheres of 1.8 mm
mill:
  speed_rpm: 65
