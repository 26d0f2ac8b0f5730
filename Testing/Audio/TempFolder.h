// A fresh folder per test for the audio tests that write files (ctest runs the tests as
// separate processes, maybe in parallel, so each needs its own).
#ifndef SonicVolume_Testing_TempFolder_h
#define SonicVolume_Testing_TempFolder_h

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

/// mkdtemp under GoogleTest's TempDir, named prefix-XXXXXX; empty (with a failure recorded)
/// when it cannot be made.
inline std::string MakeTempFolder(const char* prefix)
{
  std::string tmpl =
    (std::filesystem::path(::testing::TempDir()) / (std::string(prefix) + "-XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr)
  {
    ADD_FAILURE() << "mkdtemp " << tmpl << ": " << std::strerror(errno);
    return std::string();
  }
  return buf.data();
}

/// Removes the folder and everything in it, quietly.
inline void RemoveTempFolder(const std::filesystem::path& folder)
{
  std::error_code ec;
  std::filesystem::remove_all(folder, ec);
}

#endif
