# Drop test, formula B at 4 m/s: the paper's impacts at the bottom of the mill (3.5).
ribbon:
  formula: B
impact:
  speed: 4
  zone: bottom
