// Result folders, CSV and JSON output, plots (see output.h).
#include "lift/output.h"

#include "lift/data_paths.h"

#include <rbdl/rbdl_errors.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <set>

namespace sinew {
namespace lift {

namespace fs = std::filesystem;
using RigidBodyDynamics::Errors::RBDLInvalidFileError;

namespace {

// The staging folders of the live StagedFolders, for the signal handler: fixed
// storage, since a handler may not allocate or lock.
constexpr int kSignalSlots = 8;
constexpr size_t kSlotPath = 4096;
std::atomic<bool> slot_used[kSignalSlots];
char slot_path[kSignalSlots][kSlotPath];
std::mutex slots_mutex;  // registration only (never taken by the handler)
int live_slots = 0;
struct sigaction previous_int, previous_term;
// Child processes that write into a staging folder: ended (and waited for)
// before the folders are removed, so that nothing writes into them again.
constexpr int kChildSlots = 64;
std::atomic<pid_t> child_pid[kChildSlots];

/// Removes the entries of the open folder `fd` and, depth-first, of its
/// subfolders (at most `depth` levels down), with async-signal-safe calls only.
void removeEntriesFromHandler(int fd, int depth) {
#ifdef __linux__
  alignas(8) char buffer[2048];
  for (int round = 0; round < 1000; ++round) {
    ::lseek(fd, 0, SEEK_SET);
    const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
    if (n <= 0) return;
    bool removed = false;
    for (long offset = 0; offset < n;) {
      struct Entry {
        uint64_t ino;
        int64_t off;
        unsigned short reclen;
        unsigned char type;
        char name[1];
      };
      const Entry* e = reinterpret_cast<const Entry*>(buffer + offset);
      offset += e->reclen;
      const char* name = e->name;
      if (name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'))) continue;
      if (::unlinkat(fd, name, 0) == 0) {
        removed = true;
        continue;
      }
      if (depth > 0) {  // a folder: empty it first (O_NOFOLLOW: never leave the tree)
        const int sub = ::openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (sub >= 0) {
          removeEntriesFromHandler(sub, depth - 1);
          ::close(sub);
        }
      }
      if (::unlinkat(fd, name, AT_REMOVEDIR) == 0) removed = true;
    }
    if (!removed) return;
  }
#else
  (void)fd, (void)depth;
#endif
}

/// Removes a staging folder and everything in it (the program's own files and
/// its starts' folders), with async-signal-safe calls only.
void removeStagingFromHandler(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) {
    removeEntriesFromHandler(fd, 8);
    ::close(fd);
  }
  ::rmdir(path);
}

void onTerminatingSignal(int signal_number) {
  for (int k = 0; k < kChildSlots; ++k)
    if (const pid_t pid = child_pid[k].load(std::memory_order_acquire); pid > 0)
      ::kill(pid, SIGTERM);
  for (int k = 0; k < kChildSlots; ++k)
    if (const pid_t pid = child_pid[k].exchange(0); pid > 0) ::waitpid(pid, nullptr, 0);
  for (int k = 0; k < kSignalSlots; ++k)
    if (slot_used[k].load(std::memory_order_acquire)) removeStagingFromHandler(slot_path[k]);
  // Then what the signal did before: by default, end the program by it.
  ::sigaction(signal_number, signal_number == SIGINT ? &previous_int : &previous_term, nullptr);
  ::raise(signal_number);
}

int registerStaging(const std::string& path) {
  if (path.size() >= kSlotPath) return -1;
  std::lock_guard<std::mutex> lock(slots_mutex);
  for (int k = 0; k < kSignalSlots; ++k) {
    if (slot_used[k].load()) continue;
    std::memcpy(slot_path[k], path.c_str(), path.size() + 1);
    slot_used[k].store(true, std::memory_order_release);
    if (live_slots++ == 0) {
      struct sigaction action {};
      action.sa_handler = onTerminatingSignal;
      sigemptyset(&action.sa_mask);
      // A signal the program ignores (SIGINT in a background job) stays ignored.
      ::sigaction(SIGINT, nullptr, &previous_int);
      ::sigaction(SIGTERM, nullptr, &previous_term);
      if (previous_int.sa_handler != SIG_IGN) ::sigaction(SIGINT, &action, nullptr);
      if (previous_term.sa_handler != SIG_IGN) ::sigaction(SIGTERM, &action, nullptr);
    }
    return k;
  }
  return -1;  // more live folders than slots: those are not cleaned on a signal
}

void unregisterStaging(int slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(slots_mutex);
  slot_used[slot].store(false, std::memory_order_release);
  if (--live_slots == 0) {
    ::sigaction(SIGINT, &previous_int, nullptr);
    ::sigaction(SIGTERM, &previous_term, nullptr);
  }
}

}  // namespace

void registerChildProcess(pid_t pid) {
  for (int k = 0; k < kChildSlots; ++k) {
    pid_t empty = 0;
    if (child_pid[k].compare_exchange_strong(empty, pid)) return;
  }
  throw RigidBodyDynamics::Errors::RBDLError("registerChildProcess: more than " +
                                             std::to_string(kChildSlots) + " child processes");
}

void unregisterChildProcess(pid_t pid) {
  for (int k = 0; k < kChildSlots; ++k) {
    pid_t expected = pid;
    if (child_pid[k].compare_exchange_strong(expected, 0)) return;
  }
}

namespace {

/// What a marker file says: the entries its program wrote and whether the
/// result was complete; `valid` false when there is no readable marker.
struct Marker {
  bool valid = false, complete = false;
  std::set<std::string> entries;
};

Marker readMarker(const fs::path& folder) {
  Marker m;
  std::ifstream in(folder / StagedFolder::kMarkerFile);
  std::string line;
  if (!in || !std::getline(in, line) || line != "sinew-results 1") return m;
  m.valid = true;
  while (std::getline(in, line)) {
    if (line.rfind("entry ", 0) == 0) m.entries.insert(line.substr(6));
    if (line == "status complete") m.complete = true;
  }
  return m;
}

std::string refusal(const std::string& folder, const std::string& program, const std::string& why) {
  return "cannot write the results into '" + folder + "': " + why +
         "; choose another folder with --out (" + program + " replaces only folders it wrote)";
}

/// Throws unless `target` may be replaced by a result of `program`: it does
/// not exist, is an empty folder, or is a result folder holding only what its
/// marker lists.
void checkReplaceable(const fs::path& target, const std::string& program) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (status.type() == fs::file_type::not_found) return;
  const std::string name = target.string();
  if (ec) throw RBDLInvalidFileError(refusal(name, program, ec.message()));
  if (fs::is_symlink(status))
    throw RBDLInvalidFileError(refusal(name, program, "it is a symbolic link"));
  if (!fs::is_directory(status))
    throw RBDLInvalidFileError(refusal(name, program, "it exists and is not a folder"));
  const Marker marker = readMarker(target);
  for (fs::directory_iterator it(target, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    if (marker.valid && (entry == StagedFolder::kMarkerFile || marker.entries.count(entry)))
      continue;
    throw RBDLInvalidFileError(refusal(
        name, program,
        marker.valid ? "it holds '" + entry + "', which the earlier run did not write"
                     : "it is a folder that no Sinew program wrote (it holds '" + entry + "')"));
  }
  if (ec) throw RBDLInvalidFileError(refusal(name, program, ec.message()));
}

/// `folder` without trailing separators and "." / ".." steps; throws for the
/// folders no program may replace: the root, the working directory and its parents.
std::string normalisedResultFolder(const std::string& folder, const std::string& program) {
  if (folder.empty()) throw RBDLInvalidFileError("expected a result folder, got ''");
  fs::path path = fs::path(folder).lexically_normal();
  while (!path.empty() && !path.has_filename() && path != path.root_path())
    path = path.parent_path();  // "res/" -> "res"
  const std::string reason = "it is the working directory, one of its parents or the root";
  if (path.empty() || path == "." || path == ".." || path.filename() == ".." ||
      path == path.root_path())
    throw RBDLInvalidFileError(refusal(folder, program, reason));
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  for (const fs::path& form :
       {fs::absolute(path, ec).lexically_normal(), fs::weakly_canonical(path, ec)}) {
    if (ec || form.empty()) continue;
    fs::path trimmed = form;
    while (!trimmed.has_filename() && trimmed != trimmed.root_path())
      trimmed = trimmed.parent_path();
    if (trimmed == trimmed.root_path())
      throw RBDLInvalidFileError(refusal(folder, program, reason));
    // Is the working directory inside (or equal to) the folder?
    const fs::path rest = cwd.lexically_relative(trimmed);
    if (!rest.empty() && *rest.begin() != "..")
      throw RBDLInvalidFileError(refusal(folder, program, reason));
  }
  return path.string();
}

/// A name next to `base` that nothing has: base, base-2, base-3 ...
fs::path unusedName(const std::string& base) {
  std::error_code ec;
  for (int n = 1; n < 1000; ++n) {
    const fs::path candidate = n == 1 ? base : base + "-" + std::to_string(n);
    if (fs::symlink_status(candidate, ec).type() == fs::file_type::not_found) return candidate;
  }
  throw RBDLInvalidFileError("cannot find an unused name next to '" + base + "'");
}

}  // namespace

StagedFolder::StagedFolder(std::string folder, std::string program)
    : folder_(normalisedResultFolder(folder, program)), program_(std::move(program)) {
  checkReplaceable(folder_, program_);
  std::error_code ec;
  const fs::path parent = fs::path(folder_).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec)
    throw RBDLInvalidFileError("cannot create the folder '" + parent.string() +
                               "': " + ec.message());
  // A fresh folder of our own: create_directory() fails on an existing one.
  const std::string base = folder_ + ".partial-" + std::to_string(::getpid());
  for (int n = 1; n < 1000 && staging_.empty(); ++n) {
    const std::string candidate = n == 1 ? base : base + "-" + std::to_string(n);
    if (fs::create_directory(candidate, ec) && !ec)
      staging_ = candidate;
    else if (ec && ec != std::errc::file_exists)
      throw RBDLInvalidFileError("cannot create the folder '" + candidate + "': " + ec.message());
  }
  if (staging_.empty())
    throw RBDLInvalidFileError("cannot create a staging folder next to '" + folder_ + "'");
  signal_slot_ = registerStaging(fs::absolute(staging_).string());
}

StagedFolder::~StagedFolder() {
  unregisterStaging(signal_slot_);
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string StagedFolder::file(const std::string& name) const {
  return staging_ + "/" + name;
}

std::string StagedFolder::commit(bool complete) {
  std::string marker = "sinew-results 1\nprogram " + program_ + "\nstatus " +
                       (complete ? "complete" : "incomplete") + "\n";
  std::error_code ec;
  for (fs::directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec))
    marker += "entry " + it->path().filename().string() + "\n";
  writeTextFile(file(kMarkerFile), marker);

  // An unfinished run never replaces a complete result: it goes beside it.
  std::string target = folder_;
  if (!complete && readMarker(folder_).complete) target = folder_ + ".interrupted";
  checkReplaceable(target, program_);
  if (fs::symlink_status(target, ec).type() == fs::file_type::not_found) {
    fs::rename(staging_, target, ec);
    if (ec)
      throw RBDLInvalidFileError("cannot move '" + staging_ + "' to '" + target +
                                 "': " + ec.message());
  } else {
    // Set the earlier result aside, move the new one in, then delete the earlier one
    // (checkReplaceable: only what its program wrote); put it back if the move fails.
    const fs::path aside = unusedName(target + ".old-" + std::to_string(::getpid()));
    fs::rename(target, aside, ec);
    if (ec)
      throw RBDLInvalidFileError("cannot move the earlier result '" + target +
                                 "' aside: " + ec.message());
    fs::rename(staging_, target, ec);
    if (ec) {
      std::error_code restore;
      fs::rename(aside, target, restore);
      throw RBDLInvalidFileError("cannot move '" + staging_ + "' to '" + target +
                                 "': " + ec.message());
    }
    fs::remove_all(aside, ec);
  }
  committed_ = true;
  unregisterStaging(signal_slot_);
  signal_slot_ = -1;
  return target;
}

void writeTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!(out << text) || !(out.flush())) throw RBDLInvalidFileError("cannot write '" + path + "'");
}

void writeCsv(const std::string& path, const std::vector<std::string>& header,
              const std::vector<std::vector<double>>& rows) {
  std::ostringstream out;
  out << std::setprecision(10);
  for (size_t k = 0; k < header.size(); ++k)
    out << (k ? "," : "") << header[k];
  out << "\n";
  for (const std::vector<double>& row : rows) {
    for (size_t k = 0; k < row.size(); ++k)
      out << (k ? "," : "") << row[k];
    out << "\n";
  }
  writeTextFile(path, out.str());
}

namespace {
std::string encode(double value) {
  if (!std::isfinite(value)) return "null";
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}
}  // namespace

JsonObject& JsonObject::add(const std::string& key, double value) {
  members_.emplace_back(key, encode(value));
  nested_.push_back(false);
  children_.emplace_back();
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, const std::string& value) {
  members_.emplace_back(key, quote(value));
  nested_.push_back(false);
  children_.emplace_back();
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, bool value) {
  members_.emplace_back(key, value ? "true" : "false");
  nested_.push_back(false);
  children_.emplace_back();
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, const JsonObject& value) {
  members_.emplace_back(key, "");
  nested_.push_back(true);
  children_.push_back(value);
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, const std::vector<double>& values) {
  std::string list = "[";
  for (size_t k = 0; k < values.size(); ++k)
    list += (k ? ", " : "") + encode(values[k]);
  members_.emplace_back(key, list + "]");
  nested_.push_back(false);
  children_.emplace_back();
  return *this;
}

std::string JsonObject::str(int indent) const {
  const std::string pad(static_cast<size_t>(indent) + 2, ' ');
  std::string out = "{\n";
  for (size_t k = 0; k < members_.size(); ++k) {
    out += pad + quote(members_[k].first) + ": " +
           (nested_[k] ? children_[k].str(indent + 2) : members_[k].second);
    out += k + 1 < members_.size() ? ",\n" : "\n";
  }
  return out + std::string(static_cast<size_t>(indent), ' ') + "}";
}

bool runPlotScript(const std::string& kind, const std::string& folder,
                   const std::vector<std::string>& extra) {
  std::cout << std::flush;  // keep the program's report before the script's
#ifdef SINEW_LIFT_PLOT_SCRIPT
  const std::string script = findScript("plot_lift.py", SINEW_LIFT_PLOT_SCRIPT);
#else
  const std::string script = findScript("plot_lift.py", "");
#endif
  if (script.empty() || !fs::exists("/usr/bin/python3")) {
    std::cerr << "plots skipped: /usr/bin/python3 or plot_lift.py not found\n";
    return false;
  }
  std::string command = "/usr/bin/python3 '" + script + "' " + kind + " '" + folder + "'";
  for (const std::string& argument : extra)
    command += " '" + argument + "'";
  command += " 1>&2";
  if (std::system(command.c_str()) != 0) {
    std::cerr << "plots failed: " << command << "\n";
    return false;
  }
  return true;
}

}  // namespace lift
}  // namespace sinew
