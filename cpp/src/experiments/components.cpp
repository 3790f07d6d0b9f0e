// Compiles the concept checks of experiments/components.hpp into the library.
#include "mobman/experiments/components.hpp"
