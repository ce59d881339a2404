# Shear cell, Table 9 condition A_50rpm_50mm: formula A fragments, sheared and sieved at
# 3.35 mm until all have passed; compared with Table 9's column for this condition.
# Stress and strain: Table 8's max stress and strain of this condition (data/paper).
ribbon:
  formula: A
load:
  condition: A_50rpm_50mm
