/// @file
/// RBDL's muscle add-on CSV helpers (global scope, as RBDL declares them):
/// matrices of numbers as comma-separated rows, one row a line.
#ifndef RBDL_MUSCLE_CSVTOOLS_H
#define RBDL_MUSCLE_CSVTOOLS_H

#include <string>
#include <vector>

#include <rbdl/rbdl_config.h>

/// Reads the comma-separated numbers of `filename`, skipping its first
/// `startingRow` lines (a header) and empty lines; every row must have as
/// many columns as the first. RBDLInvalidFileError when the file cannot be
/// read, RBDLFileParseError (naming line and column) for an entry that is
/// not a number or a row of another length.
RBDL_DLLAPI std::vector<std::vector<double> > readMatrixFromFile(const std::string& filename,
                                                                 int startingRow);

/// Writes dataMatrix to `filename` (replacing it), one row a line, entries
/// separated by ", " in scientific notation with 16 digits, after `header`
/// as the first line when it has more than one character.
/// RBDLInvalidFileError when the file cannot be written.
RBDL_DLLAPI void printMatrixToFile(const std::vector<std::vector<double> >& dataMatrix,
                                   const std::string& header, const std::string& filename);

/// As above, for a matrix of integers (written as integers).
RBDL_DLLAPI void printMatrixToFile(const std::vector<std::vector<int> >& dataMatrix,
                                   const std::string& header, const std::string& filename);

#endif
