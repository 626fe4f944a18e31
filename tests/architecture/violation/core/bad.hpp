// A deliberate violation for the checker's own test.
#include "io/schema.hpp"
