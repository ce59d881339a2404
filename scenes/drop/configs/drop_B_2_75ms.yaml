# Drop test, formula B at 2.75 m/s: the paper's impacts at the top of the mill (3.5).
ribbon:
  formula: B
impact:
  speed: 2.75
  zone: top
