#include "math/interpolation.hpp"
