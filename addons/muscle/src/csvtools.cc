// Sinew: RBDL's CSV helpers of the muscle add-on, with errors that name the
// file, line and column instead of RBDL's silent zeros.
#include "rbdl/addons/muscle/csvtools.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <rbdl/rbdl_errors.h>

namespace {

[[noreturn]] void parseError(const std::string& filename, int line, std::size_t column,
                             const std::string& what) {
  std::ostringstream msg;
  msg << "readMatrixFromFile: " << filename << ", line " << line << ", column " << column << ": "
      << what;
  throw RigidBodyDynamics::Errors::RBDLFileParseError(msg.str());
}

/// Parses one comma-separated line into numbers.
std::vector<double> parseRow(const std::string& text, const std::string& filename, int line) {
  std::vector<double> row;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string entry =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const char* begin = entry.c_str();
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(begin, &end);
    const bool rest_blank =
        end != begin && entry.find_first_not_of(" \t\r", end - begin) == std::string::npos;
    if (!rest_blank || errno == ERANGE) {
      const std::size_t first = entry.find_first_not_of(" \t\r");
      const std::size_t last = entry.find_last_not_of(" \t\r");
      const std::string shown =
          first == std::string::npos ? std::string() : entry.substr(first, last - first + 1);
      parseError(filename, line, row.size() + 1, "expected a number, got '" + shown + "'");
    }
    row.push_back(value);
    if (comma == std::string::npos) return row;
    start = comma + 1;
  }
}

template <typename T>
void printMatrix(const std::vector<std::vector<T> >& dataMatrix, const std::string& header,
                 const std::string& filename, bool scientific) {
  std::ofstream file(filename.c_str());
  if (!file)
    throw RigidBodyDynamics::Errors::RBDLInvalidFileError("printMatrixToFile: cannot write '" +
                                                          filename + "'");
  if (scientific) {
    file << std::scientific;
    file.precision(16);
  }
  if (header.length() > 1) file << header << "\n";
  for (const std::vector<T>& row : dataMatrix) {
    for (std::size_t j = 0; j < row.size(); ++j)
      file << (j > 0 ? ", " : "") << row[j];
    file << "\n";
  }
  if (!file)
    throw RigidBodyDynamics::Errors::RBDLInvalidFileError("printMatrixToFile: writing '" +
                                                          filename + "' failed");
}

}  // namespace

std::vector<std::vector<double> > readMatrixFromFile(const std::string& filename, int startingRow) {
  std::ifstream file(filename.c_str());
  if (!file)
    throw RigidBodyDynamics::Errors::RBDLInvalidFileError("readMatrixFromFile: cannot open '" +
                                                          filename + "'");
  std::vector<std::vector<double> > matrix;
  std::string text;
  int line = 0;
  while (std::getline(file, text)) {
    ++line;
    if (line <= startingRow) continue;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<double> row = parseRow(text, filename, line);
    if (!matrix.empty() && row.size() != matrix.front().size()) {
      std::ostringstream what;
      what << "expected " << matrix.front().size() << " columns (as the first row), got "
           << row.size();
      parseError(filename, line, row.size(), what.str());
    }
    matrix.push_back(std::move(row));
  }
  return matrix;
}

void printMatrixToFile(const std::vector<std::vector<double> >& dataMatrix,
                       const std::string& header, const std::string& filename) {
  printMatrix(dataMatrix, header, filename, true);
}

void printMatrixToFile(const std::vector<std::vector<int> >& dataMatrix, const std::string& header,
                       const std::string& filename) {
  printMatrix(dataMatrix, header, filename, false);
}
