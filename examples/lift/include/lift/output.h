// Result folders of the lift programs: written in a staging folder and moved
// into place only when complete, so a failed run never leaves files that look
// like results; small JSON and CSV writers; the plotting script.
#ifndef SINEW_LIFT_OUTPUT_H
#define SINEW_LIFT_OUTPUT_H

#include <sstream>
#include <string>
#include <vector>

namespace sinew {
namespace lift {

/// A result folder staged as "<folder>.partial" until commit().
class StagedFolder {
 public:
  /// Creates an empty "<folder>.partial". Throws RBDLInvalidFileError when it cannot.
  explicit StagedFolder(std::string folder);
  /// Removes the staging folder unless commit() succeeded.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Path of a file inside the staging folder.
  std::string file(const std::string& name) const;
  /// Replaces <folder> by the staged folder.
  void commit();
  const std::string& folder() const { return folder_; }

 private:
  std::string folder_, staging_;
  bool committed_ = false;
};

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
