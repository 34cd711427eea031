// SPDX-License-Identifier: MIT
#include "output_folder.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

#include "scene.hpp"

namespace pdem::damper {
namespace {

// A new file folder/.name.XXXXXX (mkstemp: a random name, O_CREAT | O_EXCL,
// so an existing file or link of that name is never opened); its path is
// returned through `path`, its descriptor as the result (-1 with errno set).
int create_temporary(const std::string& folder, const std::string& name, std::string& path) {
  std::string pattern = folder + "/." + name + ".XXXXXX";
  const int fd = ::mkstemp(pattern.data());
  path = pattern;
  if (fd >= 0) {
    // mkstemp creates the file for its owner only; an output is as readable as any file the user creates.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
  }
  return fd;
}

// The folders this process created and has not written yet, for the signal
// handler: a run ended by SIGINT, SIGTERM or SIGHUP (a Ctrl-C, a timeout, a
// closed terminal) removes them where still empty, as a failed run does.
// Fixed storage and an atomic count: the handler may only call rmdir.
constexpr int max_pending = 8;
char pending[max_pending][4096];
std::atomic<int> pending_count{0};

extern "C" void remove_pending_and_reraise(int signal) {
  for (int k = 0; k < std::min(pending_count.load(), max_pending); ++k)
    if (pending[k][0] != '\0') ::rmdir(pending[k]);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void register_pending(const std::string& absolute) {
  const int k = pending_count.load();
  if (k >= max_pending || absolute.size() >= sizeof pending[0]) return;
  std::memcpy(pending[k], absolute.c_str(), absolute.size() + 1);
  pending_count.store(k + 1);
}

void unregister_pending(const std::string& absolute) {
  for (int k = 0; k < std::min(pending_count.load(), max_pending); ++k)
    if (absolute == pending[k]) pending[k][0] = '\0';
}

bool write_all(int fd, const std::string& content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += written, left -= static_cast<std::size_t>(written);
  }
  return true;
}

}  // namespace

void remove_created_folders_on_signals() {
  // A signal the caller ignores stays ignored: under nohup (SIGHUP) or in a background job of a shell
  // script (SIGINT), pdem must go on running.
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    std::signal(s, remove_pending_and_reraise);
  }
}

OutputFolder::OutputFolder(std::string path, const std::vector<std::string>& names, std::string option)
    : folder_(std::move(path)), option_(std::move(option)) {
  if (folder_.empty()) return;
  const std::string& folder = folder_;
  std::error_code error;
  auto refuse = [&](const std::string& cause) {
    if (created_) std::filesystem::remove(folder, error);
    throw SceneError(option_ + " " + folder + ": " + cause);
  };
  if (std::filesystem::exists(folder, error) && !std::filesystem::is_directory(folder, error))
    refuse("exists and is not a folder");
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(folder, error)) &&
      !std::filesystem::exists(folder, error))
    refuse("is a symbolic link to a folder that does not exist");
  created_ = std::filesystem::create_directories(folder, error);
  if (error) refuse("cannot create the folder: " + error.message());
  if (created_) {
    // Made absolute once here: the destructor must not throw (absolute() does where the working folder is gone).
    absolute_ = std::filesystem::absolute(folder, error).string();
    if (!error) register_pending(absolute_);
  }
  for (const std::string& name : names) {
    if (std::filesystem::is_directory(folder + "/" + name, error)) refuse(name + " there is a folder, not a file");
    // A FIFO, device or socket would be replaced by a regular file (a planted link is replaced, never followed).
    const auto status = std::filesystem::symlink_status(folder + "/" + name, error);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
        !std::filesystem::is_symlink(status))
      refuse(name + " there is not a regular file (a FIFO, device or socket): pdem would replace it");
  }
  std::string probe;
  const int fd = create_temporary(folder, "probe", probe);
  if (fd < 0) refuse(std::string("cannot create files in it: ") + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

OutputFolder::~OutputFolder() {
  std::error_code error;
  if (created_ && !written_) std::filesystem::remove(folder_, error);  // only if still empty
  if (!absolute_.empty()) unregister_pending(absolute_);
}

void OutputFolder::write(const std::vector<OutputFile>& files) {
  if (folder_.empty()) return;
  const std::string& folder = folder_;
  std::vector<std::string> temporaries;
  auto fail = [&](const std::string& message) {
    for (const std::string& t : temporaries) ::unlink(t.c_str());
    throw std::runtime_error(message);
  };
  for (const OutputFile& file : files) {
    std::string path;
    const int fd = create_temporary(folder, file.name, path);
    if (fd < 0) fail("cannot create a file in " + folder + ": " + std::strerror(errno));
    temporaries.push_back(path);
    // A file rewritten keeps its permissions (a result made private stays private), from before its new
    // content is written.
    struct stat old {};
    if (::lstat((folder + "/" + file.name).c_str(), &old) == 0 && S_ISREG(old.st_mode))
      ::fchmod(fd, old.st_mode & 07777);
    const bool written = write_all(fd, file.content);
    const int write_errno = errno;
    // close() reports errors of delayed writes (NFS, quotas) that write() did not.
    if (::close(fd) != 0 || !written)
      fail("cannot write " + folder + "/" + file.name + ": " + std::strerror(written ? errno : write_errno) +
           "; nothing was written");
  }
  // Two commands writing into one folder at once would interleave their renames (model.csv of one beside
  // model.json of the other): the renames are made under an exclusive lock on the folder, so that the
  // folder holds one command's files or the other's. (Released when the descriptor closes.)
  const int lock = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock >= 0)
    while (::flock(lock, LOCK_EX) != 0 && errno == EINTR) {
    }
  struct LockRelease {
    int fd;
    ~LockRelease() {
      if (fd >= 0) ::close(fd);
    }
  } release{lock};
  for (std::size_t k = 0; k < files.size(); ++k)
    if (std::rename(temporaries[k].c_str(), (folder + "/" + files[k].name).c_str()) != 0) {
      const std::string cause = std::strerror(errno), failed = temporaries[k];
      temporaries.erase(temporaries.begin(), temporaries.begin() + static_cast<std::ptrdiff_t>(k));  // in place
      fail("cannot rename " + failed + " to " + folder + "/" + files[k].name + ": " + cause);
    }
  written_ = true;
  if (!absolute_.empty()) unregister_pending(absolute_);
}

}  // namespace pdem::damper
