// Result files that appear only when the run succeeds, and the signal
// handling that removes their temporary files and stops a run at Ctrl-C.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <atomic>
#include <string>
#include <string_view>

namespace dexcube::scenarios {

// Ctrl-C for long runs. After catch_interrupts(), the first SIGINT, SIGTERM
// or SIGHUP only sets interrupt_flag(): a solve, sweep or pave stops as at
// a time limit (Termination::Interrupted) and writes what it proved. A
// second one removes the temporary output files, clears the progress line
// (when `progress_line`) and kills the process with that signal, as the
// first does when catch_interrupts() was not called.
void catch_interrupts(bool progress_line);
const std::atomic<bool>& interrupt_flag();
// The same stop without a signal, and its reset, for a caller that runs
// several tasks in one process and catches interrupts its own way (the
// Python module: Ctrl-C is Python's KeyboardInterrupt). One flag for the
// process: it stops every task running at the time.
void request_interrupt();
void clear_interrupt();

// Where --json (and --certificate, --csv, --svg, --vtk, --obj) write. The
// path "-" is standard output. Any other path is checked at construction,
// before the run: a directory, a missing or unwritable directory, a block
// device or a socket, a name longer than NAME_MAX, and an existing file
// this user could not write (access(W_OK), and its permission bits judged
// as for an ordinary user: a 0444 file, or another user's file without a
// write bit for us) are refused (std::runtime_error naming the flag). A
// regular file (or a path not there yet) gets a temporary file beside it,
// ".NAME.dexcube-tmp.PID" in the same directory (NAME shortened to its
// first 32 bytes, "~" and a hash when that would exceed NAME_MAX), that
// commit renames into place; a replaced file keeps its mode (and its owner
// and group where the system allows: root, or a group we are in). A
// symbolic link is followed, so the result replaces its target and the
// link stays. A character device or a FIFO (/dev/stdout, /dev/null, a
// pipe) is written directly at commit, never replaced, and never blocks in
// open: a FIFO that no process opens for reading within 5 s, or an
// interrupt while waiting for one or for a full pipe, fails the commit;
// /dev/stdout and /dev/stderr (and /dev/fd/1, /proc/self/fd/1, ...) are
// written through the process's own descriptor, after what it already
// holds.
// Destroyed without commit, it removes the temporary file, and a signal
// that kills the process (SIGINT, SIGTERM, SIGHUP; see catch_interrupts)
// removes it too: a failed run leaves no result file behind. A run killed
// with SIGKILL may leave a ".NAME.dexcube-tmp.PID" file, which any later run
// writing NAME removes when process PID is gone.
class OutputFile {
 public:
  explicit OutputFile(std::string path, std::string flag = "--json");  // throws std::runtime_error
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  bool to_stdout() const { return path_ == "-"; }
  const std::string& path() const { return path_; }
  const std::string& flag() const { return flag_; }
  // Writes the JSON (indented, full double precision) and renames the file
  // into place; throws std::runtime_error on any I/O failure.
  void commit(const nlohmann::json& result);
  // The same for any text (the figures), written as it is.
  void commit_text(std::string_view text);
  // commit_text in two steps, so that several outputs appear together or
  // not at all: stage writes the temporary file (and syncs it), or keeps
  // the text for a device; publish renames it into place, or writes the
  // device. publish_order() is 0 for a device or standard output (written
  // first: the writes that can still fail), 1 for a rename.
  void stage(std::string_view text);
  // The staged text in parts, for a file written as it is made (the 3D
  // figures): append writes each part to the temporary file (or keeps it
  // for a device); stage then writes the last part and syncs. Nothing
  // reaches the destination before publish.
  void append(std::string_view text);
  void publish();
  int publish_order() const { return direct_ || to_stdout() ? 0 : 1; }

 private:
  std::string path_;
  std::string flag_;
  std::string target_;   // the regular file the rename replaces (a link's target)
  std::string temp_;
  std::string pending_;  // staged text for a device or standard output
  bool direct_ = false;  // a character device or FIFO: written directly
  int direct_fd_ = -1;   // /dev/stdout or /dev/stderr: through descriptor 1 or 2
  bool staged_ = false;
  bool replaces_ = false;  // an existing regular file: its mode (and owner) are kept
  unsigned mode_ = 0;
  unsigned uid_ = 0, gid_ = 0;
  int fd_ = -1;
  int slot_ = -1;  // which signal-cleanup slot holds temp_
};

// What names the same file as `path` for any other path: "dev:inode" of
// the file it reaches (through symbolic links) when there is one, else
// its absolute path with the symbolic links of its directories resolved;
// "" for a character device or FIFO, which any number of outputs may share.
std::string file_identity(const std::string& path);

}  // namespace dexcube::scenarios
