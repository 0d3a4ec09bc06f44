#include "math/lighting.hpp"
