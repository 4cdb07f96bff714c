// RBDL 3.3 program including only <rbdl/addons/muscle/csvtools.h>: a table
// written and read back (into the current directory).
#include <rbdl/addons/muscle/csvtools.h>

#include <iostream>

int main() {
  std::vector<std::vector<double> > table(2, std::vector<double>(2));
  table[0][0] = 1.;
  table[0][1] = 0.25;
  table[1][0] = 2.;
  table[1][1] = -0.5;
  printMatrixToFile(table, "x,y", "compat_header_csvtools.csv");
  std::vector<std::vector<int> > counts(1, std::vector<int>(2, 3));
  printMatrixToFile(counts, "a,b", "compat_header_csvtools_int.csv");
  std::vector<std::vector<double> > back = readMatrixFromFile("compat_header_csvtools.csv", 1);
  std::vector<std::vector<double> > ints = readMatrixFromFile("compat_header_csvtools_int.csv", 1);
  if (back != table || ints.size() != 1 || ints[0][1] != 3.) return 1;
  std::cout << "rbdl/addons/muscle/csvtools.h: ok" << std::endl;
  return 0;
}
