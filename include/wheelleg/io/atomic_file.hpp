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

/// Stream to a temporary sibling of `path`; commit() renames it onto `path`. Destroying an
/// uncommitted AtomicFile removes the temporary file, and so does a signal. Failures throw
/// InputError naming the path: the folder does not exist or is not writable, the target
/// exists and is not a regular file (a folder, a device, a socket: rename() would replace
/// it), or the name is not valid UTF-8 (it could not be reported in JSON output).
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames onto the target path.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string tmp_path_;
  std::ofstream out_;
  TempPathGuard guard_;
  bool committed_ = false;
};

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

  /// The checks the constructor makes on `target` (valid UTF-8; a folder if it exists), for
  /// a command to run before its computation, so a bad --out fails at once.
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
