#include "apfm/sim/shape.h"
