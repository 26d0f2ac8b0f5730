// Tests pending (being written now).
#include <gtest/gtest.h>
