// Data and script lookup of the lift programs (see data_paths.h).
#include "lift/data_paths.h"

#include <rbdl/rbdl_errors.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace sinew {
namespace lift {

namespace fs = std::filesystem;
using RigidBodyDynamics::Errors::RBDLInvalidFileError;

namespace {

bool isFile(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

/// The installed data folder, from the executable's folder and the relative
/// path bin -> share/sinew of the install layout (CMake's install dirs).
std::string installedDataDirectory() {
#ifdef SINEW_LIFT_BIN_TO_DATA
  const fs::path to_data = SINEW_LIFT_BIN_TO_DATA;
  if (to_data.is_absolute()) return to_data.string();
  const std::string exe_dir = executableDirectory();
  if (exe_dir.empty()) return "";
  return (fs::path(exe_dir) / to_data).lexically_normal().string();
#else
  return "";
#endif
}

std::string sourceDataDirectory() {
#ifdef SINEW_LIFT_SOURCE_DATA_DIR
  return SINEW_LIFT_SOURCE_DATA_DIR;
#else
  return "";
#endif
}

}  // namespace

std::string executableDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  return exe.parent_path().string();
}

std::string findDataDirectory(const std::string& relative) {
  const char* environment = std::getenv("SINEW_DATA_DIR");
  if (environment && *environment) {
    // An explicit choice: a wrong one is an error, not a reason to use other data.
    if (isFile(fs::path(environment) / relative)) return environment;
    throw RBDLInvalidFileError("SINEW_DATA_DIR='" + std::string(environment) +
                               "': expected a data folder holding '" + relative +
                               "', got none (unset it to use the installed data)");
  }
  std::vector<std::string> looked;
  for (const std::string& candidate : {installedDataDirectory(), sourceDataDirectory()}) {
    if (candidate.empty()) continue;
    if (isFile(fs::path(candidate) / relative)) return candidate;
    looked.push_back(candidate);
  }
  std::string places;
  for (const std::string& place : looked)
    places += (places.empty() ? "'" : ", '") + place + "'";
  throw RBDLInvalidFileError("cannot find the data file '" + relative + "': looked in " +
                             (places.empty() ? std::string("no folder") : places) +
                             "; give the data folder with --data DIR or SINEW_DATA_DIR");
}

std::string findTrialDirectory(const std::string& data_option) {
  if (data_option.empty()) return findDataDirectory("stoop2/time_stoop2.csv") + "/stoop2";
  if (isFile(fs::path(data_option) / "stoop2" / "time_stoop2.csv")) return data_option + "/stoop2";
  return data_option;
}

std::string findScript(const std::string& name, const std::string& source_path) {
  const std::string installed = installedDataDirectory();
  if (!installed.empty() && isFile(fs::path(installed) / "scripts" / name))
    return (fs::path(installed) / "scripts" / name).string();
  if (!source_path.empty() && isFile(source_path)) return source_path;
  return "";
}

}  // namespace lift
}  // namespace sinew
