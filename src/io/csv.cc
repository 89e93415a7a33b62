#include "ifd/io/csv.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "glog/logging.h"
#include "ifd/io/files.h"

namespace ifd {
namespace {

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// A CSV number, locale-independently (std::from_chars), with an optional
// sign: the whole field or nothing.
bool ParseCsvNumber(const std::string& field, double* value) {
  std::string text = field;
  if (!text.empty() && text[0] == '+') text.erase(0, 1);
  if (text.empty() || text[0] == '+') return false;
  const char* const end = text.data() + text.size();
  const std::from_chars_result result =
      std::from_chars(text.data(), end, *value, std::chars_format::general);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(*value);
}

}  // namespace

std::string JoinCsvLine(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ",";
    const std::string& f = fields[i];
    if (f.find_first_of(",\"") == std::string::npos) {
      line += f;
    } else {
      line += "\"";
      for (const char c : f)
        line += c == '"' ? std::string("\"\"") : std::string(1, c);
      line += "\"";
    }
  }
  return line;
}

bool SplitCsvLine(const std::string& line, std::vector<std::string>* fields) {
  fields->assign(1, "");
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields->back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields->back() += c;
      }
    } else if (c == '"' && fields->back().empty()) {
      quoted = true;
    } else if (c == ',') {
      fields->emplace_back();
    } else {
      fields->back() += c;
    }
  }
  return !quoted;
}

int CsvTable::Column(const std::string& name) const {
  for (size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == name) return static_cast<int>(c);
  }
  return -1;
}

void AppendExact(double value, std::string* out, bool comma) {
  // Sign, 17 digits, point and exponent: 24 characters at most.
  char buffer[32];
  char* begin = buffer;
  if (comma) *begin++ = ',';
  const std::to_chars_result end = std::to_chars(
      begin, buffer + sizeof(buffer), value, std::chars_format::general, 17);
  CHECK(end.ec == std::errc()) << "to_chars";
  out->append(buffer, end.ptr);
}

std::string Exact(double value) {
  std::string text;
  AppendExact(value, &text);
  return text;
}

bool ParseCsv(const std::string& text, const std::string& source,
              CsvTable* table, std::string* error) {
  *table = CsvTable();
  // A UTF-8 byte-order mark before the header (spreadsheet exports).
  const size_t begin = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  int line_number = 0;
  size_t at = begin;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    ++line_number;
    if (Trim(line).empty()) continue;
    std::vector<std::string> fields;
    if (!SplitCsvLine(line, &fields)) {
      *error = source + ":" + std::to_string(line_number) +
               ": a quoted field is not closed";
      return false;
    }
    for (std::string& f : fields) f = Trim(f);
    if (table->columns.empty()) {
      for (size_t c = 0; c < fields.size(); ++c) {
        for (size_t d = 0; d < c; ++d) {
          if (fields[c] == fields[d]) {
            *error = source + ":" + std::to_string(line_number) +
                     ": duplicate column '" + fields[c] + "' in the header";
            return false;
          }
        }
      }
      table->columns = fields;
      continue;
    }
    if (fields.size() != table->columns.size()) {
      *error = source + ":" + std::to_string(line_number) + ": " +
               std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(table->columns.size());
      return false;
    }
    std::vector<double> row(fields.size());
    for (size_t c = 0; c < fields.size(); ++c) {
      if (!ParseCsvNumber(fields[c], &row[c])) {
        // Bounded: a field is quoted up to 40 characters.
        const std::string shown =
            fields[c].size() > 40 ? fields[c].substr(0, 40) + "..." : fields[c];
        *error = source + ":" + std::to_string(line_number) + ": column " +
                 table->columns[c] + ": '" + shown + "' is not a finite number";
        return false;
      }
    }
    table->rows.push_back(std::move(row));
  }
  if (table->columns.empty()) {
    *error = source + ": the file is empty (no header row)";
    return false;
  }
  if (table->rows.empty()) {
    *error = source + ": the file has a header but no data rows";
    return false;
  }
  return true;
}

bool ReadCsv(const std::string& path, CsvTable* table, std::string* error) {
  std::string text;
  return ReadWholeFile(path, &text, error) &&
         ParseCsv(text, path, table, error);
}

}  // namespace ifd
