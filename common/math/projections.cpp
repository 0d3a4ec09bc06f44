#include "math/projections.hpp"
