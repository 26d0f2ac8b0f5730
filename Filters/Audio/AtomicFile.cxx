// SonicVolume audio: atomic file replacement (WriteFileAtomically in AudioFormats.h), shared
// by the WAV and MIDI writers: a temporary file in the same folder, written, flushed and
// renamed over the target. Plain C++17 plus POSIX (mkstemp, fsync, rename); no VTK.
#include "AudioFormats.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace sonicvolume
{

namespace
{

std::string ErrnoText(int err)
{
  return std::strerror(err);
}

// The process umask without changing it (umask(2) can only be read by setting it, which
// races with other threads creating files). Linux reports it in /proc/self/status.
mode_t CurrentUmask()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, 6, "Umask:") == 0)
    {
      return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8) & 0777);
    }
  }
  return 022;
}

// The file a path finally names: symbolic links of the last component followed (relative
// targets against the link's folder), so that replacing the file keeps the links. A dangling
// link names the file it points to (which is then created).
std::string FollowLinks(const std::string& path)
{
  std::string p = path;
  for (int hop = 0; hop < 40; ++hop) // the kernel's own limit on nested links
  {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode))
    {
      return p;
    }
    std::vector<char> buffer(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 2);
    const ssize_t n = ::readlink(p.c_str(), buffer.data(), buffer.size() - 1);
    if (n <= 0)
    {
      return p;
    }
    std::string target(buffer.data(), static_cast<std::size_t>(n));
    const std::size_t slash = p.find_last_of('/');
    if (target[0] != '/' && slash != std::string::npos)
    {
      target = p.substr(0, slash + 1) + target;
    }
    p = target;
  }
  return p;
}
} // namespace

bool WriteFileAtomically(const std::string& requested, const std::vector<unsigned char>& bytes,
  std::string& error)
{
  if (requested.empty())
  {
    error = "empty output path";
    return false;
  }
  if (requested.back() == '/')
  {
    error = "output path '" + requested + "' names a directory, not a file";
    return false;
  }
  // Through a symbolic link: replace the file it points to, not the link.
  const std::string path = FollowLinks(requested);
  const std::size_t slash = path.find_last_of('/');
  const std::string dir =
    slash == std::string::npos ? std::string(".") : (slash == 0 ? std::string("/") : path.substr(0, slash));

  // A short temporary name in the same folder (the rename must not cross file systems): a
  // suffix on the file's own name would make names near the 255-byte limit fail.
  std::string tmp = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) +
    ".sonicvolume-XXXXXX";
  std::vector<char> name(tmp.begin(), tmp.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
  {
    const int err = errno;
    error = "cannot create a temporary file in directory '" + dir + "' to write '" + path +
      "': " + ErrnoText(err);
    return false;
  }
  tmp.assign(name.data());
  const auto fail = [&](const std::string& what, int err, bool open) {
    if (open)
    {
      ::close(fd);
    }
    ::unlink(tmp.c_str());
    error = what + ": " + ErrnoText(err) + " (nothing written; '" + path + "' left as it was)";
    return false;
  };

  // mkstemp creates the file 0600; give it the mode an ordinary new file would get (0666 less
  // the umask), or keep the mode of the file it replaces.
  mode_t mode = 0666 & ~CurrentUmask();
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode))
  {
    mode = st.st_mode & 07777;
  }
  if (::fchmod(fd, mode) != 0)
  {
    return fail("cannot set the mode of temporary file '" + tmp + "'", errno, true);
  }

  const unsigned char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0)
  {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      return fail("cannot write temporary file '" + tmp + "'", errno, true);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0)
  {
    return fail("cannot flush temporary file '" + tmp + "' to disk", errno, true);
  }
  if (::close(fd) != 0)
  {
    return fail("cannot close temporary file '" + tmp + "'", errno, false);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0)
  {
    return fail("cannot rename temporary file '" + tmp + "' to '" + path + "'", errno, false);
  }
  // Make the rename itself durable; failure here does not undo a completed replacement.
  const int dirFd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dirFd >= 0)
  {
    ::fsync(dirFd);
    ::close(dirFd);
  }
  return true;
}

} // namespace sonicvolume
