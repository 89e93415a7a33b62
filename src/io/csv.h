// CSV text, the one reader and writer of the project's CSV files: numbers
// written exactly (AppendExact) and read locale-independently, a header row
// of unique column names and rows of finite numbers. Fields are separated
// by commas, surrounding blanks are trimmed, and there is no quoting (no
// field of these files holds a comma).
#ifndef IFD_IO_CSV_H_
#define IFD_IO_CSV_H_

#include <string>
#include <vector>

namespace ifd {

// Numbers in the CSV files: the characters of printf's "%.17g" (17
// significant digits, so that every double reads back exactly), written by
// std::to_chars, which the standard defines as that conversion and which
// does it without printf's multi-precision arithmetic (printf took 3-4 s
// of the files of n = 100001). Appends value to *out, after a comma if
// `comma`.
void AppendExact(double value, std::string* out, bool comma = false);
std::string Exact(double value);

// A CSV table with a header row; values parsed as doubles.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int Column(const std::string& name) const;  // -1 if absent
};
// Reads a CSV file; false with *error naming the file, line and problem
// (unreadable, empty, duplicate column, ragged row, non-numeric or
// non-finite value). A UTF-8 byte-order mark before the header is skipped;
// numbers are read locale-independently. ParseCsv does the same on text,
// `source` naming it in messages (also the entry point of fuzz/).
bool ReadCsv(const std::string& path, CsvTable* table, std::string* error);
bool ParseCsv(const std::string& text, const std::string& source,
              CsvTable* table, std::string* error);

}  // namespace ifd

#endif  // IFD_IO_CSV_H_
