#include "math/rotations.hpp"
