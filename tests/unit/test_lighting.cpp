// Unit tests for common/math/lighting against GLM / Eigen / closed forms.
#include <gtest/gtest.h>

#include "math/lighting.hpp"
