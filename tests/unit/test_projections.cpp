// Unit tests for common/math/projections against GLM / Eigen / closed forms.
#include <gtest/gtest.h>

#include "math/projections.hpp"
