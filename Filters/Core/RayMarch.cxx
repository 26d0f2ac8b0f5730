#include "RayMarch.h"

// Implementation pending (being written now).
