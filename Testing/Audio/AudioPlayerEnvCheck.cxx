// Player checks that need their own OpenAL configuration, which OpenAL Soft reads once per
// process (so each runs as its own ctest with its own environment):
//   AudioPlayerEnvCheck nodevice          with ALSOFT_DRIVERS naming no real backend: opening
//                                          the default device fails with a clear message
//   AudioPlayerEnvCheck wave OUT.wav      with ALSOFT_CONF selecting the wave-file backend
//                                          writing OUT.wav: a short buffer played in real time
//                                          (0.25 s) is found in the file bit for bit
// Exit status 0 on success; every failure says what differed.
#include "AudioPlayer.h"
#include "OpenALClickRemoval.h"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace sonicvolume;

namespace
{
int Fail(const std::string& message)
{
  std::fprintf(stderr, "FAIL: %s\n", message.c_str());
  return 1;
}

std::uint32_t U32(const std::vector<unsigned char>& b, size_t at)
{
  return b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (std::uint32_t(b[at + 3]) << 24);
}
std::uint16_t U16(const std::vector<unsigned char>& b, size_t at)
{
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}

// A RIFF/WAVE reader for what OpenAL's wave writer produces (WAVE_FORMAT_EXTENSIBLE or
// IEEE float, 32-bit float samples): written here so the check does not share code with the
// player or the project's own WAV writer.
bool ReadFloatWav(const std::string& path, int& channels, int& rate, std::vector<float>& samples,
  std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() < 12 || std::memcmp(b.data(), "RIFF", 4) != 0 || std::memcmp(b.data() + 8, "WAVE", 4) != 0)
  {
    error = path + " is not a RIFF/WAVE file (" + std::to_string(b.size()) + " bytes)";
    return false;
  }
  bool haveFormat = false;
  for (size_t at = 12; at + 8 <= b.size();)
  {
    const std::uint32_t size = U32(b, at + 4);
    const size_t body = at + 8;
    if (std::memcmp(b.data() + at, "fmt ", 4) == 0 && size >= 16)
    {
      const int tag = U16(b, body);
      channels = U16(b, body + 2);
      rate = static_cast<int>(U32(b, body + 4));
      const int bits = U16(b, body + 14);
      const bool extensibleFloat = tag == 0xFFFE && size >= 40 && U16(b, body + 24) == 3;
      if (!(tag == 3 || extensibleFloat) || bits != 32)
      {
        error = "not 32-bit float samples (format tag " + std::to_string(tag) + ", " +
          std::to_string(bits) + " bits)";
        return false;
      }
      haveFormat = true;
    }
    else if (std::memcmp(b.data() + at, "data", 4) == 0 && haveFormat)
    {
      const size_t bytes = std::min<size_t>(size, b.size() - body);
      samples.resize(bytes / 4);
      std::memcpy(samples.data(), b.data() + body, samples.size() * 4);
      return true;
    }
    at = body + size + (size & 1);
  }
  error = "no fmt/data chunks in " + path;
  return false;
}

int NoDevice()
{
  AudioPlayer player;
  PlaybackDevice d; // the default device
  std::string error;
  if (player.Open(d, error))
  {
    return Fail("the default device opened although no backend should be usable: " + player.DeviceName());
  }
  if (error.find("could not open an audio output device") == std::string::npos ||
    error.find("WAV") == std::string::npos)
  {
    return Fail("unclear message: " + error);
  }
  std::string playError;
  if (player.Play(playError) || player.IsOpen())
  {
    return Fail("a player without a device claims to play");
  }
  std::printf("no device: %s\n", error.c_str());
  return 0;
}

int Wave(const std::string& out)
{
  std::remove(out.c_str());
  const int rate = 48000;
  const size_t frames = rate / 4; // 0.25 s: the wave backend runs in real time
  std::mt19937 gen(42);
  std::uniform_real_distribution<float> u(0.05f, 0.9f);
  std::vector<float> left(frames), right(frames);
  for (size_t i = 0; i < frames; ++i)
  {
    // never zero, with alternating signs, so the start is found by the first non-zero sample
    left[i] = (i % 2 ? -1.0f : 1.0f) * u(gen);
    right[i] = (i % 3 ? 1.0f : -1.0f) * u(gen);
  }
  std::string error;
  {
    AudioPlayer player;
    if (!player.Open(PlaybackDevice(), error))
    {
      return Fail("the wave backend did not open: " + error);
    }
    std::printf("device: %s\n", player.DeviceName().c_str());
    if (!player.SetAudio(left, right, rate, error) || !player.Play(error))
    {
      return Fail(error);
    }
    const auto start = std::chrono::steady_clock::now();
    while (player.IsPlaying())
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (std::chrono::steady_clock::now() - start > std::chrono::seconds(5))
      {
        return Fail("playback did not finish within 5 s");
      }
    }
    // Let the backend write a little silence after the end, then close (which finalises
    // the file's header).
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  int channels = 0, fileRate = 0;
  std::vector<float> samples;
  if (!ReadFloatWav(out, channels, fileRate, samples, error))
  {
    return Fail(error);
  }
  if (channels != 2 || fileRate != rate)
  {
    return Fail("file format " + std::to_string(channels) + " channels at " + std::to_string(fileRate) + " Hz");
  }
  size_t first = 0;
  while (first < samples.size() && samples[first] == 0.0f)
  {
    ++first;
  }
  if (first % 2 != 0)
  {
    return Fail("the first sound is in the right channel");
  }
  const size_t at = first / 2;
  if (samples.size() / 2 < at + frames)
  {
    return Fail("the file holds " + std::to_string(samples.size() / 2 - at) + " frames from the start of the sound, expected " + std::to_string(frames));
  }
  for (size_t i = 0; i < frames; ++i)
  {
    if (std::memcmp(&samples[2 * (at + i)], &left[i], 4) != 0 ||
      std::memcmp(&samples[2 * (at + i) + 1], &right[i], 4) != 0)
    {
      return Fail("frame " + std::to_string(i) + " differs: (" + std::to_string(samples[2 * (at + i)]) + ", " +
        std::to_string(samples[2 * (at + i) + 1]) + ") instead of (" + std::to_string(left[i]) + ", " +
        std::to_string(right[i]) + ")");
    }
  }
  // Then silence, but for OpenAL Soft's own fade of the last frame (1.20 and later).
  size_t bad = 0;
  if (!sonicvolume::testing::SilentAfterClickRemoval(samples, at + frames, samples.size() / 2, &bad))
  {
    return Fail("sound after the end of the buffer, " + std::to_string(bad - at - frames) +
      " frames after it: " + std::to_string(samples[2 * bad]));
  }
  std::printf("wave file: %zu frames, the buffer bit for bit from frame %zu\n", samples.size() / 2, at);
  return 0;
}
} // namespace

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "nodevice")
  {
    return NoDevice();
  }
  if (mode == "wave" && argc > 2)
  {
    return Wave(argv[2]);
  }
  std::fprintf(stderr, "usage: AudioPlayerEnvCheck nodevice | wave OUT.wav\n");
  return 2;
}
