#include "dexcube/scenarios/output_file.hpp"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <thread>

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <utility>

namespace dexcube::scenarios {
namespace {

// The temporary files a signal must remove, one slot per live OutputFile
// (the JSON result and the --svg/--vtk/--obj figures); fixed buffers
// because the handler may only make async-signal-safe calls.
constexpr int kTempSlots = 8;
char g_temp_path[kTempSlots][4096] = {};

// Lock-free, so the handler may set it (async-signal-safe).
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
volatile std::sig_atomic_t g_catching = 0;       // catch_interrupts() was called
volatile std::sig_atomic_t g_clear_progress = 0;  // stderr shows a progress line

extern "C" void on_signal(int sig) {
  if (g_catching != 0 && !g_interrupted.load()) {
    g_interrupted.store(true);
    return;
  }
  for (auto& path : g_temp_path) {
    if (path[0] != '\0') ::unlink(path);
  }
  if (g_clear_progress != 0) {
    const char clear[] = "\r\033[K";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, clear, sizeof clear - 1);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_handlers() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, on_signal);
}

[[noreturn]] void io_error(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

void catch_interrupts(bool progress_line) {
  g_clear_progress = progress_line ? 1 : 0;
  g_catching = 1;
  install_handlers();
}

const std::atomic<bool>& interrupt_flag() { return g_interrupted; }

void request_interrupt() { g_interrupted.store(true); }

void clear_interrupt() { g_interrupted.store(false); }

namespace {

namespace fs = std::filesystem;

// The path a symbolic link at `path` leads to (relative targets resolved
// against the link's directory), or `path` when it is none; a chain is
// followed up to 40 links, as the kernel does.
fs::path through_links(fs::path path) {
  std::error_code ec;
  for (int i = 0; i < 40 && fs::is_symlink(fs::symlink_status(path, ec)); ++i) {
    const fs::path to = fs::read_symlink(path, ec);
    if (ec) break;
    path = to.is_absolute() ? to : path.parent_path() / to;
  }
  return path;
}

fs::path resolved(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(path), ec);
  if (ec) p = fs::path(path);
  p = through_links(p);
  const fs::path w = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : w;
}

// A ".NAME.dexcube-tmp.PID" file whose process is gone: a run killed by
// SIGKILL left it.
void remove_stale_temps(const fs::path& dir, const std::string& prefix) {
  std::error_code ec;
  fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec);
  if (ec) return;
  for (const fs::directory_entry& e : it) {
    const std::string name = e.path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    long pid = 0;
    const char* first = name.data() + prefix.size();
    const char* last = name.data() + name.size();
    const auto r = std::from_chars(first, last, pid);
    if (r.ec != std::errc() || r.ptr != last || pid <= 0) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) ::unlink(e.path().c_str());
  }
}

// The longest file name the directory takes (NAME_MAX, 255 bytes on
// Linux's file systems).
std::size_t name_max(const fs::path& dir) {
  const long n = ::pathconf(dir.empty() ? "." : dir.c_str(), _PC_NAME_MAX);
  return n > 0 ? static_cast<std::size_t>(n) : std::size_t{NAME_MAX};
}

// The part of the temporary file's name that stands for `name`: the name
// itself, or, when ".NAME.dexcube-tmp.PID" would not fit the directory's
// NAME_MAX (a name of 237 bytes or more), its first 32 bytes, "~" and a
// 64-bit FNV-1a hash of the whole name, so that two long names sharing
// their first bytes still get two temporary files.
std::string temp_stem(const std::string& name, std::size_t limit) {
  constexpr std::size_t kFixed = 1 + sizeof ".dexcube-tmp." - 1 + 10;  // ".", the suffix, a pid
  if (name.size() + kFixed <= limit) return name;
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : name) h = (h ^ c) * 1099511628211ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return name.substr(0, 32) + "~" + hex;
}

// Whether the permission bits of an existing file let this process write
// it, judged as for an ordinary user even when running as root: a file
// made read-only (0444), or another user's file without a group or other
// write bit that covers us, is not one to replace.
bool mode_lets_us_write(const struct stat& st) {
  if (st.st_uid == ::geteuid()) return (st.st_mode & S_IWUSR) != 0;
  bool in_group = st.st_gid == ::getegid();
  if (!in_group) {
    gid_t groups[256];
    const int n = ::getgroups(256, groups);
    for (int i = 0; i < n && !in_group; ++i) in_group = groups[i] == st.st_gid;
  }
  return (st.st_mode & (in_group ? S_IWGRP : S_IWOTH)) != 0;
}

std::string octal_mode(mode_t mode) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%04o", static_cast<unsigned>(mode & 07777));
  return buf;
}

}  // namespace

std::string file_identity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    // Two writes to one terminal or pipe destroy nothing.
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return "";
    return "dev:" + std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
  }
  return "path:" + resolved(path).string();
}

OutputFile::OutputFile(std::string path, std::string flag) : path_(std::move(path)), flag_(std::move(flag)) {
  if (path_.empty()) throw std::runtime_error(flag_ + ": empty file name");
  if (to_stdout()) return;
  const std::string named = flag_ + " " + path_;
  // The process's own standard output or error, whatever it is (a file
  // the shell opened, a pipe, a terminal): written through its descriptor,
  // after what is already there, never replaced or reopened at offset 0.
  static const std::pair<const char*, int> kOwn[] = {{"/dev/stdout", 1}, {"/dev/fd/1", 1}, {"/proc/self/fd/1", 1},
                                                     {"/dev/stderr", 2}, {"/dev/fd/2", 2}, {"/proc/self/fd/2", 2}};
  for (const auto& [name, fd] : kOwn) {
    if (path_ == name) {
      direct_ = true;
      direct_fd_ = fd;
      return;
    }
  }
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw std::runtime_error(named + ": is a directory; expected a file name");
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      // Written directly at commit (opening a FIFO now could block).
      if (::access(path_.c_str(), W_OK) != 0) io_error(named, "cannot write");
      direct_ = true;
      return;
    }
    if (!S_ISREG(st.st_mode)) {
      throw std::runtime_error(named + ": not a regular file, character device or FIFO; refused");
    }
    // The rename would replace a file that the shell's > could not write
    // (and give it our owner and the umask's mode): refused, so that a
    // read-only result or another user's file is never lost.
    if (::access(path_.c_str(), W_OK) != 0 || !mode_lets_us_write(st)) {
      throw std::runtime_error(named + ": the file exists and is not writable by this user (mode " +
                               octal_mode(st.st_mode) + ", owner uid " + std::to_string(st.st_uid) +
                               "); refusing to replace it (make it writable, remove it or choose another name)");
    }
    replaces_ = true;
    mode_ = st.st_mode & 0777;
    uid_ = st.st_uid;
    gid_ = st.st_gid;
  } else if (errno != ENOENT && errno != ENAMETOOLONG) {  // a name too long is said below
    io_error(named, "cannot write");
  }
  const fs::path target = resolved(path_);
  target_ = target.string();
  const fs::path dir = target.parent_path();
  const std::size_t longest = name_max(dir);
  if (target.filename().string().size() > longest) {
    throw std::runtime_error(named + ": the file name is " + std::to_string(target.filename().string().size()) +
                             " bytes long; expected at most " + std::to_string(longest) +
                             " (the directory's NAME_MAX)");
  }
  // (built by append: GCC 12 warns falsely about "." + std::string)
  std::string prefix(1, '.');
  prefix.append(temp_stem(target.filename().string(), longest)).append(".dexcube-tmp.");
  remove_stale_temps(dir, prefix);
  temp_ = (dir / (prefix + std::to_string(::getpid()))).string();
  if (temp_.size() >= sizeof g_temp_path[0]) throw std::runtime_error(named + ": path too long");
  for (int i = 0; i < kTempSlots && slot_ < 0; ++i) {
    if (g_temp_path[i][0] == '\0') slot_ = i;
  }
  if (slot_ < 0) throw std::runtime_error(named + ": too many output files");
  // A new file gets its mode from the umask, as the shell's > would give
  // it; a replaced one keeps its mode (set below, from a private 0600).
  const mode_t create_mode = replaces_ ? 0600 : 0666;
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, create_mode);
  if (fd_ < 0 && errno == EEXIST) {
    // Left by an earlier process with this process's id (this one never
    // has two outputs of one name): stale.
    ::unlink(temp_.c_str());
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, create_mode);
  }
  if (fd_ < 0) {
    const int err = errno;
    const std::string where = dir.empty() ? std::string(".") : dir.string();
    temp_.clear();
    errno = err;
    io_error(named, "cannot create the result file in " + where);
  }
  if (replaces_) {
    // The owner too, where the system lets us (root, or a group we are
    // in); then the mode, which fchown may have cleared bits of.
    const auto uid = static_cast<uid_t>(uid_);
    const auto gid = static_cast<gid_t>(gid_);
    if ((uid != ::geteuid() || gid != ::getegid()) && ::fchown(fd_, uid, gid) != 0) {
      [[maybe_unused]] const int r = ::fchown(fd_, static_cast<uid_t>(-1), gid);
    }
    if (::fchmod(fd_, static_cast<mode_t>(mode_)) != 0) {
      const int err = errno;
      ::close(fd_);
      fd_ = -1;
      ::unlink(temp_.c_str());
      temp_.clear();
      errno = err;
      io_error(named, "cannot keep the mode of the file it replaces");
    }
  }
  std::strcpy(g_temp_path[slot_], temp_.c_str());
  install_handlers();
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
    g_temp_path[slot_][0] = '\0';
  }
}

void OutputFile::commit(const nlohmann::json& result) { commit_text(result.dump(2) + "\n"); }

void OutputFile::commit_text(std::string_view text) {
  stage(text);
  publish();
}

namespace {

// A write error, said plainly for a pipe whose reader is gone (SIGPIPE is
// ignored, main.cpp: the write fails with EPIPE instead of killing us).
[[noreturn]] void write_error(const std::string& named) {
  if (errno == EPIPE) {
    throw std::runtime_error(named + ": cannot write: the reading end was closed before the result was written "
                             "(Broken pipe)");
  }
  io_error(named, "cannot write");
}

// Whether an interrupt arrived after `before` was read: a first Ctrl-C or
// SIGTERM while an output waits ends the wait (a later one kills the run,
// catch_interrupts).
bool interrupted_since(bool before) { return !before && g_interrupted.load(); }

// Writes all of `text` to `fd`, which may be non-blocking (a FIFO or a
// device opened with O_NONBLOCK): a full pipe is waited for with poll, so
// that an interrupt still ends the run.
void write_all(int fd, std::string_view text, const std::string& named) {
  const bool before = g_interrupted.load();
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (interrupted_since(before)) throw std::runtime_error(named + ": interrupted while writing the result");
      if (errno != EINTR) {
        pollfd p{fd, POLLOUT, 0};
        ::poll(&p, 1, 100);
      }
      continue;
    }
    if (n <= 0) write_error(named);
    done += static_cast<std::size_t>(n);
  }
}

// How long a FIFO output waits, when the result is ready, for a process to
// open it for reading (README.md, "--json FILE").
constexpr std::chrono::seconds kFifoReaderWait{5};

// Opens a character device or FIFO for writing without ever blocking in
// open: a FIFO with no reader (ENXIO) is retried every 10 ms for
// kFifoReaderWait, then refused; an interrupt ends the wait.
int open_direct(const std::string& path, const std::string& named) {
  const bool before = g_interrupted.load();
  const auto until = std::chrono::steady_clock::now() + kFifoReaderWait;
  while (true) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
    if (fd >= 0) return fd;
    if (errno == EINTR) continue;
    if (errno != ENXIO) io_error(named, "cannot open");
    if (interrupted_since(before)) {
      throw std::runtime_error(named + ": interrupted while waiting for a reader of the FIFO; nothing written");
    }
    if (std::chrono::steady_clock::now() >= until) {
      throw std::runtime_error(named + ": no process opened the FIFO for reading within " +
                               std::to_string(kFifoReaderWait.count()) +
                               " s of the result being ready; nothing written (start the reader first)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

void OutputFile::append(std::string_view text) {
  if (staged_) throw std::logic_error("OutputFile::append after stage");
  if (to_stdout() || direct_) {
    pending_.append(text);
    return;
  }
  write_all(fd_, text, flag_ + " " + path_);
}

void OutputFile::stage(std::string_view text) {
  if (to_stdout() || direct_) {
    pending_.append(text);
    staged_ = true;
    return;
  }
  staged_ = true;
  const std::string named = flag_ + " " + path_;
  write_all(fd_, text, named);
  if (::fsync(fd_) != 0) io_error(named, "cannot write");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) io_error(named, "cannot write");
}

void OutputFile::publish() {
  if (!staged_) throw std::logic_error("OutputFile::publish before stage");
  const std::string named = flag_ + " " + path_;
  if (to_stdout()) {
    errno = 0;
    std::cout << pending_ << std::flush;
    if (!std::cout) {
      const int err = errno;
      throw std::runtime_error(flag_ + " -: cannot write to standard output" +
                               (err != 0 ? std::string(": ") + std::strerror(err) : std::string()));
    }
    return;
  }
  if (direct_ && direct_fd_ >= 0) {
    std::fflush(direct_fd_ == 1 ? stdout : stderr);
    write_all(direct_fd_, pending_, named);
    return;
  }
  if (direct_) {
    const int fd = open_direct(path_, named);
    try {
      write_all(fd, pending_, named);
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0) io_error(named, "cannot write");
    return;
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) io_error(named, "cannot rename the result into place");
  temp_.clear();
  g_temp_path[slot_][0] = '\0';
}

}  // namespace dexcube::scenarios
