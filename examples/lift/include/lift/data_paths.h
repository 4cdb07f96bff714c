// Where the lift programs find their data and scripts, so that they run from
// any directory: installed (<prefix>/bin next to <prefix>/share/sinew), from a
// build tree (the source tree's data/), or wherever the user points them.
#ifndef SINEW_LIFT_DATA_PATHS_H
#define SINEW_LIFT_DATA_PATHS_H

#include <string>

namespace sinew {
namespace lift {

/// The folder of the running executable, read from /proc/self/exe; "" when
/// the link cannot be read (the installed data is then not looked for).
std::string executableDirectory();

/// The data folder (the layout of the repository's data/: stoop2/, models/,
/// authors-solutions/) that holds `relative` (e.g. "stoop2/time_stoop2.csv"),
/// looked for in this order: $SINEW_DATA_DIR when set (then only there),
/// <exe dir>/<bin-to-data> (the installed share/sinew), the source tree's data/.
/// Throws RBDLInvalidFileError naming every place looked at when none holds it.
std::string findDataDirectory(const std::string& relative);

/// The recorded stoop lift for `--data DIR`: DIR itself when given (the trial
/// folder, or a data folder holding stoop2/), else <findDataDirectory()>/stoop2.
/// A DIR without the trial is returned as given: reading it then fails with
/// the name of the missing file.
std::string findTrialDirectory(const std::string& data_option);

/// A script installed with the tools (share/sinew/scripts/<name>, found from
/// the executable's folder), else `source_path` (its place in the source tree)
/// when that exists, else "".
std::string findScript(const std::string& name, const std::string& source_path);

}  // namespace lift
}  // namespace sinew

#endif
