// placeholder
#include <gtest/gtest.h>
TEST(DropTestPaper, Placeholder) {}
