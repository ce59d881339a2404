#include "engine/formula.hpp"

namespace rm {

const FormulaProperties& formulaProperties(Formula f) {
  static const FormulaProperties a{"A", 4000.0, 0.9e-3, 20e-3, 50e-3, 60e6, 2.9e6};
  static const FormulaProperties b{"B", 7000.0, 0.45e-3, 26e-3, 50e-3, 300e6, 4.5e6};
  return f == Formula::A ? a : b;
}

}  // namespace rm
