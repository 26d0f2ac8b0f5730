// A private temporary folder for fuzz targets whose API under test takes a path: created once
// per process under $TMPDIR (or /tmp), removed at exit. Each input is written to the same few
// file names, so a run of any length keeps a bounded footprint.
#ifndef SonicVolume_FuzzTempFile_h
#define SonicVolume_FuzzTempFile_h

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace sonicvolume_fuzz
{
inline const std::string& TempDir()
{
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/sonicvolume-fuzz-XXXXXX";
    if (!::mkdtemp(pattern.data()))
    {
      std::perror("mkdtemp");
      std::abort();
    }
    static struct Remover
    {
      std::string path;
      ~Remover()
      {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
      }
    } remover{ pattern };
    return pattern;
  }();
  return dir;
}

// Writes bytes to TempDir()/name (replacing it) and returns the path.
inline std::string WriteTemp(const std::string& name, const std::uint8_t* data, std::size_t size)
{
  const std::string path = TempDir() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f)
  {
    std::perror(path.c_str());
    std::abort();
  }
  if (size > 0 && std::fwrite(data, 1, size, f) != size)
  {
    std::perror(path.c_str());
    std::abort();
  }
  std::fclose(f);
  return path;
}
} // namespace sonicvolume_fuzz

#endif
