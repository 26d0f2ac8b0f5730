// libFuzzer target for the Standard MIDI File writer round trip: random modes and writer
// parameters -> sonicvolume::WriteMidiFile (Filters/Core/AudioFormats.h) to a file in a
// private temporary folder -> sonicvolume::ReadMidiFileNoteKeys (MidiFileReader.h, the reader
// Note Pattern Query uses) -> compared with the notes the modes should give. Built with
// clang++ -fsanitize=fuzzer,address,undefined (Testing/Fuzz/CMakeLists.txt); a crash, a
// sanitizer report or a broken invariant (__builtin_trap) fails.
//
// Expected notes, from the writer's documented rules: silent modes (SilentKey) are skipped;
// each sounding mode is a note-on at tick round(onset * ticks per second) with the tempo as
// written (round(6e7 / bpm) microseconds per quarter); notes of one key starting on the same
// tick merge into one; note-ons at one tick come in mode order. The reader must return exactly
// those keys in that order (format 0: file order), or fail only when there is no note at all.
// Invalid input (keys outside -1..127, negative or non-finite times or amplitudes, bad
// channel, program, division, tempo or velocity, gaps beyond a MIDI delta) must be refused
// with a message.
#include "AudioFormats.h"
#include "FuzzTempFile.h"
#include "MidiFileReader.h"
#include "NotePattern.h"

#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

using namespace sonicvolume;

namespace
{
void Require(bool condition)
{
  if (!condition)
  {
    __builtin_trap();
  }
}

double Time(FuzzedDataProvider& in)
{
  switch (in.ConsumeIntegralInRange<int>(0, 5))
  {
    case 0:
      return in.ConsumeFloatingPointInRange<double>(0.0, 2.0);
    case 1:
      return in.ConsumeIntegralInRange<int>(0, 40) * 0.125; // many equal ticks
    case 2:
      return in.ConsumeFloatingPointInRange<double>(0.0, 1e7);
    case 3:
    {
      const std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    case 4:
      return -in.ConsumeFloatingPointInRange<double>(0.0, 1.0);
    default:
      return in.ConsumeFloatingPointInRange<double>(0.0, 1e-3);
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  MidiFileParameters params;
  if (in.ConsumeBool())
  {
    params.ticksPerQuarter = in.ConsumeIntegralInRange<int>(-2, 0x8001);
    params.tempoBpm = in.ConsumeBool() ? in.ConsumeFloatingPointInRange<double>(-10.0, 1e8)
                                       : in.ConsumeIntegralInRange<int>(1, 400);
    params.channel = in.ConsumeIntegralInRange<int>(-1, 16);
    params.program = in.ConsumeIntegralInRange<int>(-1, 128);
    params.minVelocity = in.ConsumeFloatingPointInRange<double>(0.0, 130.0);
  }
  std::vector<Mode> modes(in.ConsumeIntegralInRange<std::size_t>(0, 200));
  for (Mode& m : modes)
  {
    const int k = in.ConsumeIntegralInRange<int>(0, 20);
    m.key = k == 0 ? SilentKey : (k == 1 ? in.ConsumeIntegralInRange<int>(-300, 300)
                                         : in.ConsumeIntegralInRange<int>(55, 70));
    if (k == 2)
      m.key = in.ConsumeIntegralInRange<int>(0, 127);
    m.onset = Time(in);
    m.duration = Time(in);
    m.amplitude = in.ConsumeBool() ? in.ConsumeFloatingPointInRange<double>(0.0, 1.0) : Time(in);
  }

  const std::string path = sonicvolume_fuzz::TempDir() + "/out.mid";
  std::string error;
  if (!WriteMidiFile(path, modes, params, error))
  {
    Require(!error.empty());
    return 0;
  }

  // The writer accepted: every parameter and every sounding mode is valid.
  Require(params.channel >= 0 && params.channel <= 15 && params.program >= 0 &&
    params.program <= 127 && params.ticksPerQuarter >= 1 && params.ticksPerQuarter <= 0x7FFF);
  const double usPerQuarter = static_cast<double>(std::lround(60.0e6 / params.tempoBpm));
  const double ticksPerSecond = params.ticksPerQuarter * 1.0e6 / usPerQuarter;
  // (tick, mode index, key) of every note-on the file must hold.
  std::vector<std::tuple<std::int64_t, std::size_t, int>> expected;
  for (std::size_t i = 0; i < modes.size(); ++i)
  {
    const Mode& m = modes[i];
    if (m.key == SilentKey)
      continue;
    Require(m.key >= 0 && m.key <= 127);
    Require(std::isfinite(m.onset) && m.onset >= 0.0 && std::isfinite(m.duration) &&
      m.duration >= 0.0 && std::isfinite(m.amplitude) && m.amplitude >= 0.0);
    const auto tick = static_cast<std::int64_t>(std::round(m.onset * ticksPerSecond));
    bool merged = false;
    for (const auto& e : expected)
    {
      merged = merged || (std::get<0>(e) == tick && std::get<2>(e) == m.key);
    }
    if (!merged)
      expected.emplace_back(tick, i, m.key);
  }
  std::sort(expected.begin(), expected.end());
  std::vector<int> expectedKeys;
  for (const auto& e : expected)
    expectedKeys.push_back(std::get<2>(e));

  std::vector<int> keys = { -5 };
  std::string readError;
  const bool read = ReadMidiFileNoteKeys(path, keys, readError);
  if (expectedKeys.empty())
  {
    Require(!read && !readError.empty()); // a file without notes is no pattern
    return 0;
  }
  Require(read);
  Require(keys == expectedKeys);
  return 0;
}
