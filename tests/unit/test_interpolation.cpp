// Unit tests for common/math/interpolation against GLM / Eigen / closed forms.
#include <gtest/gtest.h>

#include "math/interpolation.hpp"
