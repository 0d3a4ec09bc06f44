// Unit tests for common/math/rotations against GLM / Eigen / closed forms.
#include <gtest/gtest.h>

#include "math/rotations.hpp"
