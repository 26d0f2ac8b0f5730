#include "AudioFormats.h"

// Implementation pending (being written now).
