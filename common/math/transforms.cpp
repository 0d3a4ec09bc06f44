#include "math/transforms.hpp"
