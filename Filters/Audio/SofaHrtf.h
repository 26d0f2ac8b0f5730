// SonicVolume audio: measured HRTFs from SOFA files, read through libmysofa, as the core's
// HrtfSource (Filters/Core/Hrtf.h). File I/O, so not in the core. Plain C++17, no VTK.
#ifndef SonicVolume_SofaHrtf_h
#define SonicVolume_SofaHrtf_h

#include "Hrtf.h"

#include <memory>
#include <string>

namespace sonicvolume
{

/// Opens a SOFA file through libmysofa (mysofa_open: checks it, resamples it to
/// `sampleRate`, normalises its loudness, builds its lookup tree). That takes about 0.35 s,
/// so handles are cached for the whole process per (canonical path, file size, modification
/// time, sample rate), guarded by a mutex; a changed file is opened again. libmysofa's
/// per-handle scratch buffer is guarded by a per-handle lock. Returns null with a clear
/// message for a missing, unreadable or invalid file, or a rate outside [8 kHz, 384 kHz].
std::shared_ptr<const HrtfSource> OpenSofaHrtf(
  const std::string& path, double sampleRate, std::string& error);

/// How many times OpenSofaHrtf called mysofa_open in this process (a test hook for the cache).
int SofaOpenCount();

} // namespace sonicvolume

#endif
