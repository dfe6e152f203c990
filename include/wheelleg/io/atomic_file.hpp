#pragma once
/// @file atomic_file.hpp
/// Nothing is left behind. Output files are written atomically (a temporary file in the same
/// folder, then rename()); output folders are staged beside their target and renamed into
/// place only when the run has succeeded; and while any of these is live, SIGINT, SIGTERM
/// and SIGHUP remove them before the process dies (install_output_cleanup_handlers()).
#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

namespace wheelleg::io {

/// Most temporary paths (files and folders) live at once; one more throws InputError.
inline constexpr std::size_t kMaxLiveTempPaths = 4096;

/// A path removed by the signal handler while this object lives (a file is unlinked, a
/// folder is removed once empty). Registration copies the path; the handler only calls
/// unlink()/rmdir(), which are async-signal-safe.
class TempPathGuard {
 public:
  TempPathGuard() = default;
  TempPathGuard(const std::string& path, bool is_folder);
  ~TempPathGuard();
  TempPathGuard(TempPathGuard&& other) noexcept;
  TempPathGuard& operator=(TempPathGuard&& other) noexcept;
  TempPathGuard(const TempPathGuard&) = delete;
  TempPathGuard& operator=(const TempPathGuard&) = delete;
  /// Stops guarding (the path is a finished output now, or already removed).
  void release();

 private:
  long slot_ = -1;
};

/// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove every guarded path (files
/// first, then folders, deepest first), restore the default action and re-raise the signal,
/// so the exit status still says which signal ended the process. Idempotent; main() calls it.
void install_output_cleanup_handlers();

/// How an output file is written (check_output_file decides, AtomicFile follows it).
enum class OutputKind {
  Replace,  ///< a new or regular file: a temporary sibling, then rename() (atomic). A symbolic
            ///< link to a regular file is followed: the file it names is replaced, the link stays
  Direct,   ///< a FIFO or character device (/dev/null, a terminal): opened and written in place;
            ///< there is nothing to make atomic and nothing to remove on failure
  Stdout,   ///< the very file this process's stdout is (/dev/stdout, /proc/self/fd/1, however
            ///< stdout is redirected): written to std::cout
  Stderr,   ///< likewise for stderr (/dev/stderr): written to std::cerr
};

/// Where and how an output file goes.
struct OutputTarget {
  OutputKind kind = OutputKind::Replace;
  std::string path;  ///< the path written (a symbolic link resolved), or the path given
};

/// The checks every output file gets before any work starts (the CLI runs them while parsing
/// the command line, so a bad target fails at once, not after the computation). Throws
/// InputError "<path>: <why>" for: an empty name or one that is not valid UTF-8; a folder; a
/// block device (a disk: refused, never written); a socket; a symbolic link that leads nowhere;
/// a path whose folder does not exist, is not a folder or is not writable.
OutputTarget check_output_file(const std::string& path);

/// Stream to an output file. For OutputKind::Replace (see check_output_file) the stream goes to
/// a temporary sibling of the target and commit() renames it onto the target; destroying an
/// uncommitted AtomicFile removes the temporary file, and so does a signal. The other kinds are
/// written in place. Failures throw InputError naming the path.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return *os_; }
  /// Flushes and closes; for Replace, renames onto the target path.
  void commit();
  const std::string& path() const { return path_; }
  OutputKind kind() const { return target_.kind; }

 private:
  std::string path_;
  OutputTarget target_;
  std::string tmp_path_;
  std::ofstream out_;
  std::ostream* os_ = &out_;
  TempPathGuard guard_;
  bool committed_ = false;
};

/// Commits several files as one output: SIGINT, SIGTERM and SIGHUP are held (blocked in the
/// calling thread, which must be the only one running) from the first rename to the last, so a
/// signal finds either every file still temporary (and removes them all) or every file in place,
/// never some of them. A commit that throws leaves the files before it in place and the rest
/// removed, as their own commit() would.
void commit_together(const std::vector<AtomicFile*>& files);

/// Writes `content` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& content);

/// Creates a directory (and parents); failure throws InputError naming it. Inside a live
/// StagedFolder the created folders belong to the stage (removed with it on failure).
void ensure_directory(const std::string& dir);

/// An output folder that appears only when the run succeeds. Everything is written under
/// path(), a hidden folder beside the target (in its nearest existing ancestor, so the final
/// rename stays on one file system); commit() renames it onto the target, or, when the
/// target folder already exists, moves each file into it (replacing files of the same
/// name, one rename each). Destroying an uncommitted stage (an exception, a failed run)
/// removes it and everything in it; a signal does the same through the cleanup handlers.
/// The target, when it exists, must be a folder (InputError naming it otherwise).
class StagedFolder {
 public:
  explicit StagedFolder(std::string target);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Where to write: the staging folder.
  const std::string& path() const { return stage_; }
  const std::string& target() const { return target_; }
  /// Moves the staged content into place. Failures throw InputError naming the target.
  void commit();

  /// The checks the constructor makes on `target`, for a command to run before its
  /// computation, so a bad --out fails at once: a non-empty, valid UTF-8 name; a folder if it
  /// exists (anything else, /dev/null included, is refused: a folder of results has no
  /// "discard" device); the nearest existing ancestor a writable folder.
  static void check_target(const std::string& target);

  /// Called by AtomicFile and ensure_directory: keeps `path` (inside a live stage) guarded
  /// until the stage is committed or removed.
  static void adopt(const std::string& path, bool is_folder);

 private:
  std::string target_;
  std::string stage_;
  std::vector<TempPathGuard> guards_;
  bool done_ = false;
};

}  // namespace wheelleg::io
