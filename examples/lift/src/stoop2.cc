// Reading the recorded trial (see stoop2.h).
#include "lift/stoop2.h"

#include <rbdl/rbdl_errors.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sinew {
namespace lift {

using RigidBodyDynamics::Errors::RBDLFileParseError;
using RigidBodyDynamics::Errors::RBDLInvalidFileError;

const int kLumpedColumns[15] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 13, 14, 15, 16, 17};

namespace {

[[noreturn]] void parseError(const std::string& path, int line, int column,
                             const std::string& what) {
  std::ostringstream msg;
  msg << path << ":" << line;
  if (column > 0) msg << ":" << column;
  msg << ": " << what;
  throw RBDLFileParseError(msg.str());
}

std::string trim(const std::string& s) {
  const size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

}  // namespace

MatrixNd readNumericCsv(const std::string& path, int expected_columns, int skip_header_lines) {
  std::ifstream file(path);
  if (!file) throw RBDLInvalidFileError("cannot open '" + path + "'");
  std::vector<std::vector<double>> rows;
  std::string text;
  int line = 0;
  while (std::getline(file, text)) {
    ++line;
    if (line <= skip_header_lines) continue;
    if (trim(text).empty()) continue;
    std::vector<double> values;
    std::stringstream fields(text);
    std::string field;
    int column = 0;
    while (std::getline(fields, field, ',')) {
      ++column;
      const std::string value = trim(field);
      if (value.empty()) parseError(path, line, column, "empty field");
      errno = 0;
      char* end = nullptr;
      const double x = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0')
        parseError(path, line, column, "not a number: '" + value + "'");
      // ERANGE on a subnormal (|x| < DBL_MIN) is an underflow, not an error.
      if (!std::isfinite(x) || (errno == ERANGE && std::fabs(x) > 1.))
        parseError(path, line, column, "non-finite value '" + value + "'");
      values.push_back(x);
    }
    if (!text.empty() && trim(text).back() == ',')
      parseError(path, line, column + 1, "empty field");
    const int expected = expected_columns > 0 ? expected_columns
                         : rows.empty()       ? static_cast<int>(values.size())
                                              : static_cast<int>(rows.front().size());
    if (static_cast<int>(values.size()) != expected) {
      std::ostringstream what;
      what << "expected " << expected << " columns, got " << values.size();
      parseError(path, line, 0, what.str());
    }
    rows.push_back(std::move(values));
  }
  if (rows.empty()) parseError(path, line, 0, "no data rows");
  MatrixNd m(rows.size(), rows.front().size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j)
      m(i, j) = rows[i][j];
  return m;
}

Stoop2Trial loadStoop2(const std::string& directory) {
  Stoop2Trial trial;
  trial.directory = directory;
  const auto file = [&](const char* name) { return directory + "/" + name; };
  trial.time = readNumericCsv(file("time_stoop2.csv"), 1).col(0);
  trial.q = readNumericCsv(file("q_stoop2.csv"), 21);
  trial.qdot = readNumericCsv(file("qDot_stoop2.csv"), 21);
  trial.qddot = readNumericCsv(file("qDotDot_stoop2.csv"), 21);
  trial.tau = readNumericCsv(file("tau_stoop2.csv"), 21);
  trial.plates = readNumericCsv(file("stoop2_F1Cop1F2Cop2_2D.csv"), 13);
  const struct {
    const char* name;
    const MatrixNd& m;
  } files[] = {{"q_stoop2.csv", trial.q},
               {"qDot_stoop2.csv", trial.qdot},
               {"qDotDot_stoop2.csv", trial.qddot},
               {"tau_stoop2.csv", trial.tau},
               {"stoop2_F1Cop1F2Cop2_2D.csv", trial.plates}};
  for (const auto& f : files)
    if (f.m.rows() != trial.time.size()) {
      std::ostringstream msg;
      msg << file(f.name) << ": expected " << trial.time.size()
          << " rows (as time_stoop2.csv), got " << f.m.rows();
      throw RBDLFileParseError(msg.str());
    }
  for (int i = 0; i < trial.rows(); ++i)
    if (std::fabs(trial.plates(i, 0) - 27.9 - trial.time[i]) > 1e-9) {
      std::ostringstream msg;
      msg << file("stoop2_F1Cop1F2Cop2_2D.csv") << ":" << i + 1 << ":1: lab time "
          << trial.plates(i, 0) << " s does not match time_stoop2.csv row " << i + 1 << " ("
          << trial.time[i] << " s + 27.9 s)";
      throw RBDLFileParseError(msg.str());
    }
  return trial;
}

namespace {
VectorNd lumped(const MatrixNd& m, int row) {
  VectorNd v(15);
  for (int k = 0; k < 15; ++k)
    v[k] = m(row, kLumpedColumns[k]);
  return v;
}
}  // namespace

VectorNd Stoop2Trial::lumpedQ(int row) const {
  VectorNd v = lumped(q, row);
  if (row <= lastLoadedRow()) v[2] = 0.;  // the box rests flat on its plate
  return v;
}
VectorNd Stoop2Trial::lumpedQDot(int row) const {
  VectorNd v = lumped(qdot, row);
  if (row <= lastLoadedRow()) v[2] = 0.;
  return v;
}
VectorNd Stoop2Trial::lumpedQDDot(int row) const {
  VectorNd v = lumped(qddot, row);
  if (row <= lastLoadedRow()) v[2] = 0.;
  return v;
}

void Stoop2Trial::feetForce(int row, double& fx, double& fz, double& cop_x, double& cop_z) const {
  fx = plates(row, 7), fz = plates(row, 9), cop_x = plates(row, 10), cop_z = plates(row, 12);
}

void Stoop2Trial::boxPlateForce(int row, double& fx, double& fz) const {
  fx = plates(row, 1), fz = plates(row, 3) - plates(rows() - 1, 3);
}

int Stoop2Trial::lastLoadedRow() const {
  double fx, initial;
  boxPlateForce(0, fx, initial);
  int last = -1;
  for (int i = 0; i < rows(); ++i) {
    double fz;
    boxPlateForce(i, fx, fz);
    if (fz > 0.05 * initial) last = i;
  }
  return last;
}

}  // namespace lift
}  // namespace sinew
