// The recorded stoop lift (data/stoop2/, its README explains every
// column): CSV reading with errors that name file, line and column, and the
// mapping onto the lumped 15-coordinate model.
#ifndef SINEW_LIFT_STOOP2_H
#define SINEW_LIFT_STOOP2_H

#include <rbdl/rbdl_math.h>

#include <string>
#include <vector>

namespace sinew {
namespace lift {

using RigidBodyDynamics::Math::MatrixNd;
using RigidBodyDynamics::Math::VectorNd;

/// Reads a numeric CSV file (separators "," or ", "; no header unless
/// skip_header_lines > 0) with exactly `expected_columns` columns per row
/// (0: any, but the same in every row). Subnormal values that strtod reports
/// as ERANGE are kept (the trial's files contain some). Throws
/// RBDLInvalidFileError when the file cannot be opened and RBDLFileParseError
/// naming file, line (1-based) and column (1-based) for an empty or
/// non-numeric field, a non-finite value, a wrong column count or an empty file.
MatrixNd readNumericCsv(const std::string& path, int expected_columns = 0,
                        int skip_header_lines = 0);

/// The trial, as recorded (rows = 196 samples at 50 Hz).
struct Stoop2Trial {
  VectorNd time;            ///< s, 0 ... 3.90
  MatrixNd q, qdot, qddot;  ///< 21 coordinates of the authors' two-legged model
  MatrixNd tau;             ///< the authors' inverse-dynamics generalised forces (21)
  MatrixNd plates;          ///< lab time, box plate F1 (x,y,z), COP1 (x,y,z), feet plate F2, COP2
  std::string directory;

  int rows() const { return static_cast<int>(time.size()); }
  /// The 15 lumped-model coordinates of row i (README §3: columns
  /// 0-8, 12-17), box pitch set to 0 while the box rests on its plate (rows
  /// up to the last loaded sample, as the authors' loader does).
  VectorNd lumpedQ(int row) const;
  VectorNd lumpedQDot(int row) const;
  VectorNd lumpedQDDot(int row) const;
  /// Feet-plate force on the feet (x, z, N) and its centre of pressure (x, z, m), world frame.
  void feetForce(int row, double& fx, double& fz, double& cop_x, double& cop_z) const;
  /// Supporting force of the box plate on the box (x, z, N): F1 - F1(row 0) in z (README §4).
  void boxPlateForce(int row, double& fx, double& fz) const;
  /// Last row in which the box plate still carries more than 5 % of the initial load.
  int lastLoadedRow() const;
};

/// Loads and checks the trial from `directory` (row counts equal, time
/// aligned with the plates' lab time - 27.9 s). Throws as readNumericCsv, and
/// RBDLFileParseError naming both files when they disagree.
Stoop2Trial loadStoop2(const std::string& directory);

/// Columns of the lumped model in the 21-column files (README §3).
extern const int kLumpedColumns[15];

}  // namespace lift
}  // namespace sinew

#endif
