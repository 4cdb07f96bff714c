// Result folders of the lift programs: written in a staging folder and moved
// into place only when complete, so a failed run never leaves files that look
// like results and a run never deletes a user's files; small JSON and CSV
// writers; the plotting script.
#ifndef SINEW_LIFT_OUTPUT_H
#define SINEW_LIFT_OUTPUT_H

#include <sstream>
#include <string>
#include <sys/types.h>
#include <vector>

namespace sinew {
namespace lift {

/// A result folder that is written in a staging folder of its own and moved
/// into place only when complete, and that never deletes what its program did
/// not write. The staging folder "<folder>.partial-<pid>[-<n>]" is created
/// fresh (an existing folder of that name is left alone); a failed run, an
/// exception or SIGINT / SIGTERM removes it. The folder itself is replaced
/// only when it does not exist, is empty, or holds the marker file
/// (kMarkerFile) of an earlier result and nothing that marker does not list.
class StagedFolder {
 public:
  /// The file in each result folder that lists what the program wrote there
  /// and whether the result is complete (a converged study, say).
  static constexpr const char* kMarkerFile = ".sinew-results";

  /// Checks `folder` and creates its staging folder (and the folder's parents).
  /// Refuses, with RBDLInvalidFileError naming the folder and suggesting
  /// --out: "", "/", the working directory or any of its parents (".", "..",
  /// "sub/..", trailing-slash forms, absolute spellings), a symbolic link, a
  /// file, and an existing folder that `program` cannot replace (see commit()).
  /// While the object lives, SIGINT and SIGTERM first remove its staging folder.
  explicit StagedFolder(std::string folder, std::string program = "sinew");
  /// Removes the staging folder unless commit() succeeded.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Path of a file inside the staging folder.
  std::string file(const std::string& name) const;
  /// Writes the marker and moves the staged folder into place; returns where
  /// the results now are. That is folder(), unless `complete` is false and
  /// folder() holds a complete earlier result: the earlier result is kept and
  /// this one goes to "<folder>.interrupted" (replaced under the same rules).
  /// Throws RBDLInvalidFileError, with the staged results left to the
  /// destructor, when the target holds anything this program did not write.
  std::string commit(bool complete = true);
  /// The result folder (normalised: no trailing separator).
  const std::string& folder() const { return folder_; }
  /// The staging folder.
  const std::string& staging() const { return staging_; }

 private:
  std::string folder_, staging_, program_;
  bool committed_ = false;
  int signal_slot_ = -1;
};

/// Child processes that write into a live StagedFolder's staging folder (the
/// starts of a multi-start): on SIGINT or SIGTERM each gets SIGTERM and is
/// waited for before the staging folders are removed. Register a child right
/// after starting it and unregister it once it has been waited for. Throws
/// RBDLError beyond 64 children at once.
void registerChildProcess(pid_t pid);
void unregisterChildProcess(pid_t pid);

/// Writes text to a file; throws RBDLInvalidFileError naming it on failure.
void writeTextFile(const std::string& path, const std::string& text);

/// A CSV table with a header line.
void writeCsv(const std::string& path, const std::vector<std::string>& header,
              const std::vector<std::vector<double>>& rows);

/// A minimal JSON object writer (keys in insertion order).
class JsonObject {
 public:
  JsonObject& add(const std::string& key, double value);
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, bool value);
  JsonObject& add(const std::string& key, const JsonObject& value);
  JsonObject& add(const std::string& key, const std::vector<double>& values);
  std::string str(int indent = 0) const;

 private:
  std::vector<std::pair<std::string, std::string>> members_;  // key, encoded value
  std::vector<bool> nested_;
  std::vector<JsonObject> children_;
};

/// Runs the plotting script (share/sinew/scripts/plot_lift.py when installed,
/// else examples/lift/tools/plot_lift.py) with Debian's /usr/bin/python3:
/// `plot_lift.py <kind> <folder> [extra...]`. Returns false (with a message on
/// stderr) when python3 or matplotlib is missing or the script fails.
bool runPlotScript(const std::string& kind, const std::string& folder,
                   const std::vector<std::string>& extra = {});

}  // namespace lift
}  // namespace sinew

#endif
