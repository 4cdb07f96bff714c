// Result folders, CSV and JSON output, plots (see output.h).
#include "lift/output.h"

#include "lift/data_paths.h"

#include <rbdl/rbdl_errors.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

namespace sinew {
namespace lift {

namespace fs = std::filesystem;
using RigidBodyDynamics::Errors::RBDLInvalidFileError;

StagedFolder::StagedFolder(std::string folder)
    : folder_(std::move(folder)), staging_(folder_ + ".partial") {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!fs::create_directories(staging_, ec) || ec)
    throw RBDLInvalidFileError("cannot create the folder '" + staging_ + "': " + ec.message());
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string StagedFolder::file(const std::string& name) const {
  return staging_ + "/" + name;
}

void StagedFolder::commit() {
  std::error_code ec;
  fs::remove_all(folder_, ec);
  fs::rename(staging_, folder_, ec);
  if (ec)
    throw RBDLInvalidFileError("cannot move '" + staging_ + "' to '" + folder_ +
                               "': " + ec.message());
  committed_ = true;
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
