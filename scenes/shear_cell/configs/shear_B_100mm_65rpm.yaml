# Shear cell, Table 9 condition B_65rpm_100mm: formula B fragments, sheared and sieved at
# 3.35 mm until all have passed; compared with Table 9's column for this condition.
# Formula B is sheared under the A condition Table 8 names for it (the paper's choice, 3.4).
ribbon:
  formula: B
load:
  condition: B_65rpm_100mm
