// placeholder, replaced below
#include <gtest/gtest.h>
TEST(ShearCellPaper, Placeholder) {}
