#include "wheelleg/io/atomic_file.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>

#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include "wheelleg/errors.hpp"
#include "wheelleg/io/json_out.hpp"

namespace wheelleg::io {

namespace fs = std::filesystem;

namespace {

// ---- registry of live temporary paths, read by the signal handler ----------------------
// Each slot holds a heap copy of "<kind><path>" (kind 'f' file, 'd' folder) or nullptr.
// Registration and release take a mutex; the handler only loads the pointers.
std::atomic<char*> g_slots[kMaxLiveTempPaths];
std::mutex g_slots_mutex;
std::size_t g_next_slot = 0;

extern "C" void remove_live_temp_paths(int sig) {
  for (auto& s : g_slots) {
    const char* p = s.load(std::memory_order_acquire);
    if (p && p[0] == 'f') ::unlink(p + 1);
  }
  // Folders: remove the empty ones, repeating until nothing changes (deepest go first).
  for (int pass = 0; pass < 64; ++pass) {
    bool removed = false;
    for (auto& s : g_slots) {
      const char* p = s.load(std::memory_order_acquire);
      if (p && p[0] == 'd' && ::rmdir(p + 1) == 0) removed = true;
    }
    if (!removed) break;
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// ---- live stages, so files written inside one stay guarded until it is committed --------
std::mutex g_stages_mutex;
std::vector<StagedFolder*> g_stages;

bool path_inside(const std::string& path, const std::string& folder) {
  return path.size() > folder.size() + 1 && path.compare(0, folder.size(), folder) == 0 &&
         path[folder.size()] == '/';
}

void require_utf8(const std::string& path) {
  if (!valid_utf8(path)) throw InputError(path + ": file name is not valid UTF-8");
}

// Moves everything in `from` into the existing folder `to` (one rename per file).
void merge_into(const fs::path& from, const fs::path& to, const std::string& target) {
  for (const auto& e : fs::directory_iterator(from)) {
    const fs::path dest = to / e.path().filename();
    std::error_code ec;
    const auto st = fs::symlink_status(dest, ec);
    if (e.is_directory() && !e.is_symlink()) {
      if (!fs::exists(st)) {
        fs::rename(e.path(), dest, ec);
      } else if (fs::is_directory(st)) {
        merge_into(e.path(), dest, target);
        continue;
      } else {
        throw InputError(target + ": " + dest.string() + " exists and is not a folder");
      }
    } else {
      if (fs::exists(st) && !fs::is_regular_file(st))
        throw InputError(target + ": " + dest.string() + " exists and is not a regular file");
      fs::rename(e.path(), dest, ec);
    }
    if (ec) throw InputError(target + ": cannot move " + dest.string() + " into place: " + ec.message());
  }
}

}  // namespace

// ---- TempPathGuard -----------------------------------------------------------------------

TempPathGuard::TempPathGuard(const std::string& path, bool is_folder) {
  char* copy = new char[path.size() + 2];
  copy[0] = is_folder ? 'd' : 'f';
  std::memcpy(copy + 1, path.c_str(), path.size() + 1);
  std::lock_guard<std::mutex> lock(g_slots_mutex);
  for (std::size_t n = 0; n < kMaxLiveTempPaths; ++n) {
    const std::size_t i = (g_next_slot + n) % kMaxLiveTempPaths;
    if (g_slots[i].load(std::memory_order_relaxed) == nullptr) {
      g_slots[i].store(copy, std::memory_order_release);
      g_next_slot = i + 1;
      slot_ = static_cast<long>(i);
      return;
    }
  }
  delete[] copy;
  throw InputError(path + ": more than " + std::to_string(kMaxLiveTempPaths) +
                   " temporary output paths at once");
}

TempPathGuard::~TempPathGuard() { release(); }

TempPathGuard::TempPathGuard(TempPathGuard&& other) noexcept : slot_(other.slot_) { other.slot_ = -1; }

TempPathGuard& TempPathGuard::operator=(TempPathGuard&& other) noexcept {
  if (this != &other) {
    release();
    slot_ = other.slot_;
    other.slot_ = -1;
  }
  return *this;
}

void TempPathGuard::release() {
  if (slot_ < 0) return;
  char* p = g_slots[static_cast<std::size_t>(slot_)].exchange(nullptr, std::memory_order_acq_rel);
  delete[] p;
  slot_ = -1;
}

void install_output_cleanup_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa {};
    sa.sa_handler = remove_live_temp_paths;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, sig);
    sa.sa_flags = 0;
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      // A signal ignored by the parent (nohup) stays ignored.
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

// ---- output targets ----------------------------------------------------------------------

namespace {

/// The folder `path` would be created in: it must exist, be a folder and be writable.
void require_writable_folder_of(const std::string& shown, const fs::path& path) {
  fs::path dir = path.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (!fs::exists(st)) throw InputError(shown + ": folder " + dir.string() + " does not exist");
  if (!fs::is_directory(st)) throw InputError(shown + ": " + dir.string() + " is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) throw InputError(shown + ": folder " + dir.string() + " is not writable");
}

/// True when `st` is the file open on descriptor `fd`.
bool same_file_as_fd(const struct stat& st, int fd) {
  struct stat f {};
  return ::fstat(fd, &f) == 0 && f.st_dev == st.st_dev && f.st_ino == st.st_ino;
}

}  // namespace

OutputTarget check_output_file(const std::string& path) {
  if (path.empty()) throw InputError("output file: empty name");
  require_utf8(path);
  OutputTarget t{OutputKind::Replace, path};
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) {  // nothing there yet: a new file
    require_writable_folder_of(path, fs::path(path));
    return t;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path + ": a symbolic link to a path that does not exist; give the file name itself");
  // The same file as stdout or stderr (/dev/stdout, or the file stdout is redirected to):
  // write through the stream, so nothing is truncated or replaced under the shell's feet.
  if (same_file_as_fd(st, 1)) return {OutputKind::Stdout, path};
  if (same_file_as_fd(st, 2)) return {OutputKind::Stderr, path};
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a folder; give a file name (e.g. " + path + "/NAME)");
  if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) return {OutputKind::Direct, path};
  if (S_ISBLK(st.st_mode))
    throw InputError(path + ": is a block device (a disk); refusing to write it (a file, a FIFO or /dev/null work)");
  if (!S_ISREG(st.st_mode))
    throw InputError(path + ": exists and is not a regular file, a FIFO or a character device (a socket?)");
  if (S_ISLNK(link.st_mode)) {
    // Replace the file the link names, in its own folder; the link itself stays.
    std::error_code ec;
    const fs::path real = fs::canonical(path, ec);
    if (ec) throw InputError(path + ": cannot resolve the symbolic link: " + ec.message());
    t.path = real.string();
  }
  require_writable_folder_of(path, fs::path(t.path));
  return t;
}

// ---- AtomicFile ------------------------------------------------------------------------

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), target_(check_output_file(path_)) {
  switch (target_.kind) {
    case OutputKind::Stdout: os_ = &std::cout; return;
    case OutputKind::Stderr: os_ = &std::cerr; return;
    case OutputKind::Direct:
      // A FIFO or device: opened in place (no O_CREAT race matters: it exists).
      out_.open(target_.path, std::ios::binary | std::ios::out);
      if (!out_) throw InputError(path_ + ": cannot open for writing");
      return;
    case OutputKind::Replace: break;
  }
  const fs::path target(target_.path);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  tmp_path_ = (dir / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()))).string();
  guard_ = TempPathGuard(tmp_path_, false);
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_ + ": cannot create file for writing");
}

AtomicFile::~AtomicFile() {
  if (!committed_ && target_.kind == OutputKind::Replace) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
}

void AtomicFile::commit() {
  if (target_.kind != OutputKind::Replace) {
    committed_ = true;
    os_->flush();
    if (out_.is_open()) out_.close();
    if (os_->fail()) throw InputError(path_ + ": write failed");
    return;
  }
  out_.flush();
  out_.close();
  if (out_.fail()) {
    std::remove(tmp_path_.c_str());
    committed_ = true;
    throw InputError(path_ + ": write failed");
  }
  // Inside a stage the finished file stays guarded until the stage is committed; guard it
  // before the rename, so no signal can find it unguarded.
  StagedFolder::adopt(target_.path, false);
  std::error_code ec;
  fs::rename(tmp_path_, target_.path, ec);
  committed_ = true;
  if (ec) {
    std::remove(tmp_path_.c_str());
    throw InputError(path_ + ": cannot rename into place: " + ec.message());
  }
  guard_.release();
}

void commit_together(const std::vector<AtomicFile*>& files) {
  sigset_t hold, before;
  sigemptyset(&hold);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&hold, sig);
  ::pthread_sigmask(SIG_BLOCK, &hold, &before);
  try {
    for (AtomicFile* f : files) f->commit();
  } catch (...) {
    ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
    throw;
  }
  ::pthread_sigmask(SIG_SETMASK, &before, nullptr);  // a held signal is delivered here
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream() << content;
  f.commit();
}

void ensure_directory(const std::string& dir) {
  require_utf8(dir);
  // Guard the folders a stage will own before creating them (deepest last: the handler
  // removes empty folders until nothing changes).
  std::vector<std::string> chain;
  for (fs::path p(dir); !p.empty() && p != p.parent_path(); p = p.parent_path()) chain.push_back(p.string());
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) StagedFolder::adopt(*it, true);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError(dir + ": cannot create output folder");
}

// ---- StagedFolder ----------------------------------------------------------------------

void StagedFolder::check_target(const std::string& target) {
  if (target.empty()) throw InputError("output folder: empty name");
  require_utf8(target);
  std::error_code ec;
  const auto st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_directory(st)) {
    const bool device = fs::is_character_file(st) || fs::is_fifo(st) || fs::is_block_file(st);
    throw InputError(target + ": exists and is not a folder" +
                     (device ? std::string(" (a folder of results has no device to discard it into; to throw the "
                                           "results away, write them to a temporary folder, e.g. \"$(mktemp -d)\")")
                             : std::string()));
  }
  if (fs::exists(st) && ::access(target.c_str(), W_OK | X_OK) != 0)
    throw InputError(target + ": folder is not writable");
  // The nearest existing ancestor must be a writable folder ("file.txt/sub" can never be made).
  for (fs::path p = fs::path(target).parent_path();; p = p.parent_path()) {
    const fs::path here = p.empty() ? fs::path(".") : p;
    const auto pst = fs::status(here, ec);
    if (fs::exists(pst)) {
      if (!fs::is_directory(pst)) throw InputError(target + ": " + here.string() + " is not a folder");
      if (::access(here.c_str(), W_OK | X_OK) != 0) throw InputError(target + ": folder " + here.string() + " is not writable");
      break;
    }
    if (p.empty() || p == p.parent_path()) break;
  }
}

StagedFolder::StagedFolder(std::string target) : target_(std::move(target)) {
  check_target(target_);
  while (target_.size() > 1 && target_.back() == '/') target_.pop_back();
  std::error_code ec;
  // Stage in the nearest existing ancestor, so commit() is a rename on one file system.
  fs::path parent = fs::path(target_).parent_path();
  while (!parent.empty() && !fs::is_directory(parent, ec)) parent = parent.parent_path();
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + fs::path(target_).filename().string() + ".stage." + std::to_string(::getpid()) +
                           "." + std::to_string(counter++);
  stage_ = parent.empty() ? name : (parent / name).string();
  guards_.emplace_back(stage_, true);
  if (!fs::create_directory(stage_, ec) || ec)
    throw InputError(target_ + ": cannot create output folder (" + (ec ? ec.message() : "exists") + ")");
  std::lock_guard<std::mutex> lock(g_stages_mutex);
  g_stages.push_back(this);
}

StagedFolder::~StagedFolder() {
  {
    std::lock_guard<std::mutex> lock(g_stages_mutex);
    g_stages.erase(std::remove(g_stages.begin(), g_stages.end(), this), g_stages.end());
  }
  if (!done_) {
    std::error_code ec;
    fs::remove_all(stage_, ec);
  }
}

void StagedFolder::adopt(const std::string& path, bool is_folder) {
  std::lock_guard<std::mutex> lock(g_stages_mutex);
  for (StagedFolder* s : g_stages) {
    if (path_inside(path, s->stage_)) {
      s->guards_.emplace_back(path, is_folder);
      return;
    }
  }
}

void StagedFolder::commit() {
  {
    std::lock_guard<std::mutex> lock(g_stages_mutex);
    g_stages.erase(std::remove(g_stages.begin(), g_stages.end(), this), g_stages.end());
  }
  std::error_code ec;
  const fs::path parent = fs::path(target_).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) throw InputError(target_ + ": cannot create output folder: " + ec.message());
  if (fs::is_directory(target_, ec)) {
    merge_into(stage_, target_, target_);
    fs::remove_all(stage_, ec);
  } else {
    fs::rename(stage_, target_, ec);
    if (ec) throw InputError(target_ + ": cannot move the output folder into place: " + ec.message());
  }
  done_ = true;
  for (auto& g : guards_) g.release();
}

}  // namespace wheelleg::io
