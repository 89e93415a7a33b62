// CSV text, the one reader and writer of the project's CSV files: numbers
// written exactly (AppendExact) and read locale-independently; a header row
// of unique column names. One quoting rule (RFC 4180) for every file: a
// field holding a comma or a double quote is written between double quotes,
// with each of its double quotes doubled, and read back the same way.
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

// One CSV line of `fields`, each quoted where it needs it (above).
std::string JoinCsvLine(const std::vector<std::string>& fields);
// The fields of one CSV line (no line break), unquoted; false where a
// quoted field is not closed.
bool SplitCsvLine(const std::string& line, std::vector<std::string>* fields);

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
