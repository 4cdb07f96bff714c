// Reading the authors' MUSCOD-II solutions (see authors_solution.h).
#include "lift/authors_solution.h"

#include "lift/stoop2.h"

#include <rbdl/rbdl_errors.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sinew {
namespace lift {

using RigidBodyDynamics::Errors::RBDLFileParseError;

namespace {

constexpr int kNodeCount = 43;
constexpr int kPhaseIntervals[3] = {15, 12, 15};
// The authors' exo base frame sits at this world position (m, x and z): their
// exo x, z are the pelvis module origin minus it.
constexpr double kExoBaseOffset[2] = {-0.019272, 0.050797};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw RBDLFileParseError(where + ": " + what);
}

const std::vector<double>& block(const MuscodBlocks& blocks, const std::string& path,
                                 const std::string& name, size_t size) {
  const auto it = blocks.find(name);
  if (it == blocks.end()) fail(path, "missing block '" + name + "'");
  if (it->second.size() != size) {
    std::ostringstream msg;
    msg << "block '" << name << "': expected " << size << " values, got " << it->second.size();
    fail(path, msg.str());
  }
  return it->second;
}

VectorNd toVector(const std::vector<double>& v) {
  return Eigen::Map<const VectorNd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

MuscodBlocks readMuscodResults(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RigidBodyDynamics::Errors::RBDLInvalidFileError("cannot open '" + path + "'");
  MuscodBlocks blocks;
  std::vector<double>* current = nullptr;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '*') continue;
    const std::string where = path + ":" + std::to_string(number);
    if (start == 0) {  // a block name, possibly followed by "! comment"
      std::string name = line.substr(0, line.find_first_of(" \t!\r"));
      current = &blocks[name];
      if (!current->empty()) fail(where, "block '" + name + "' appears twice");
      continue;
    }
    if (!current) fail(where, "a value before any block name");
    const char* text = line.c_str() + start;
    char* end = nullptr;
    const size_t colon = line.find(':', start);
    if (colon != std::string::npos) {
      const long index = std::strtol(text, &end, 10);
      if (end != line.c_str() + colon || index != static_cast<long>(current->size())) {
        std::ostringstream msg;
        msg << "expected index " << current->size() << ", got '" << line.substr(start) << "'";
        fail(where, msg.str());
      }
      text = line.c_str() + colon + 1;
    }
    errno = 0;
    const double value = std::strtod(text, &end);
    if (end == text || (errno == ERANGE && std::abs(value) > 1.)) fail(where, "malformed value");
    for (; *end && *end != '!'; ++end)  // "! FR": a bound-status comment
      if (*end != ' ' && *end != '\t' && *end != '\r') fail(where, "malformed value");
    current->push_back(value);
  }
  return blocks;
}

AuthorsSolution loadAuthorsSolution(const std::string& directory, Case which) {
  const std::string path = directory + "/wholebodylifter2d.txt";
  const MuscodBlocks blocks = readMuscodResults(path);
  const LiftModel lift(which);
  const size_t n = lift.dofCount(), nu = lift.hasExo() ? 20 : 18;
  AuthorsSolution s;
  s.which = which;
  s.objective = block(blocks, path, "obj", 1)[0];
  s.kkt_tolerance = block(blocks, path, "kktt", 1)[0];
  s.durations = block(blocks, path, "h", 3);
  s.trajectory.durations = s.durations;
  int node = 0;
  for (int phase = 0; phase < 3; ++phase)
    for (int k = 0; k <= kPhaseIntervals[phase]; ++k, ++node) {
      if (k == kPhaseIntervals[phase] && phase < 2) {  // the next phase's first node
        --node;
        continue;
      }
      const std::string index = "(" + std::to_string(phase) + "," + std::to_string(k) + ")";
      s.node_times.push_back(block(blocks, path, "t" + index, 1)[0]);
      VectorNd x = toVector(block(blocks, path, "sd" + index, 2 * n));
      if (lift.hasExo()) {
        const Coordinates& c = lift.coordinates();
        x[c.exo_x] += kExoBaseOffset[0], x[c.exo_z] += kExoBaseOffset[1];
      }
      s.trajectory.states.push_back(x);
      if (node + 1 < kNodeCount) {
        s.trajectory.controls.push_back(toVector(block(blocks, path, "u" + index, nu)));
        s.control_slopes.push_back(toVector(block(blocks, path, "udot" + index, nu)));
      } else {
        s.trajectory.controls.push_back(toVector(block(blocks, path, "ue(2)", nu)));
      }
    }
  return s;
}

RigidBodyDynamics::Math::MatrixNd loadAuthorsAugmentedTrajectory(const std::string& directory) {
  return readNumericCsv(directory + "/wholebodylifter2d_augmented.txt", 110);
}

}  // namespace lift
}  // namespace sinew
