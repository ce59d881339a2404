# Drop test, formula A at 2.75 m/s: the paper's impacts at the top of the mill (3.5).
ribbon:
  formula: A
impact:
  speed: 2.75
  zone: top
