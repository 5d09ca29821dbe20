#ifndef WALKOPT_STUDY_RUN_CSV_TABLE_H_
#define WALKOPT_STUDY_RUN_CSV_TABLE_H_

#include <string>
#include <vector>

namespace walkopt {

// A CSV file read by header name, as `study plot` and `study bench --resume` read results.
// Handles double-quoted fields; no embedded newlines.
struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string& name) const;  // -1 if absent
  // The first present column of `names`, or -1.
  int FirstColumn(const std::vector<std::string>& names) const;
  // The cell as a number ("inf" and "nan" too); throws ConfigError naming file, line, column.
  double Number(size_t row, int column) const;
};
CsvTable ReadCsv(const std::string& file);      // throws ConfigError naming the file
std::string CsvField(const std::string& text);  // quoted when it holds ',', '"' or a newline

}  // namespace walkopt

#endif  // WALKOPT_STUDY_RUN_CSV_TABLE_H_
