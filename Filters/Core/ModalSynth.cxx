#include "ModalSynth.h"

// Implementation pending (being written now).
