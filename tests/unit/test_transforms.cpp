// Unit tests for common/math/transforms against GLM / Eigen / closed forms.
#include <gtest/gtest.h>

#include "math/transforms.hpp"
