// The strict CSV layer under every image-set file: a file read whole, split into lines
// (LF or CRLF, `#` lines and blank lines skipped, physical line numbers kept), a header
// mapped by name against a schema (any order, `extra_*` ignored), rows with exactly the
// header's field count, and typed field access whose errors are the one-line
// "path:line: column c: expected ..., found ..." of DATASET.md. No quoting: the format
// has none, so a `"` in a field is rejected rather than silently half-understood.
#ifndef BORESIGHT_IO_CSV_TABLE_H_
#define BORESIGHT_IO_CSV_TABLE_H_

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace boresight::io {

// The columns a file may have. Required ones must be in the header; optional ones may
// be (the caller decides what their absence means, e.g. the _ie/_je quaternion sets).
struct CsvSchema {
  std::string file_label;  // e.g. "images.csv", used in "expected a column of ..."
  std::vector<std::string> required;
  std::vector<std::string> optional;
};

// What a number must satisfy beyond being finite.
enum class NumberRule { kAny, kPositive, kNonNegative };

class CsvTable;

// One data row. Column access by name; a column absent from the header reads as "".
class CsvRow {
 public:
  int line() const { return line_; }
  std::string_view Text(const std::string& column) const;

  // A non-empty id without leading or trailing spaces.
  bool Id(const std::string& column, std::string* id, std::string* error) const;
  // A finite decimal number (std::from_chars, correctly rounded; one leading '+' is
  // allowed, whitespace is not) satisfying `rule`.
  bool Number(const std::string& column, NumberRule rule, double* value,
              std::string* error) const;
  // Like Number, but an empty field gives std::nullopt.
  bool OptionalNumber(const std::string& column, NumberRule rule,
                      std::optional<double>* value, std::string* error) const;
  // A decimal integer > 0.
  bool PositiveInt(const std::string& column, int* value, std::string* error) const;

  // "path:line: column c: expected <expected>, found <found>".
  std::string ColumnError(const std::string& column, const std::string& expected,
                          const std::string& found) const;
  // "path:line: column c: <message>" for a message already "expected ..., found ...".
  std::string ColumnMessage(const std::string& column, const std::string& message) const;
  // "path:line: expected <expected>, found <found>".
  std::string RowError(const std::string& expected, const std::string& found) const;

 private:
  friend class CsvTable;
  const CsvTable* table_ = nullptr;
  int line_ = 0;
  std::vector<std::string> fields_;
};

class CsvTable {
 public:
  CsvTable() = default;
  // Rows point back at their table, so a table stays where it was read.
  CsvTable(const CsvTable&) = delete;
  CsvTable& operator=(const CsvTable&) = delete;

  // Reads `path` (as it is to appear in errors) and checks header and rows against
  // `schema`. A missing file is "path: expected file <name>, found nothing".
  bool Read(const std::string& path, const CsvSchema& schema, std::string* error);

  const std::string& path() const { return path_; }
  int header_line() const { return header_line_; }
  bool Has(const std::string& column) const { return index_.count(column) > 0; }
  const std::vector<CsvRow>& rows() const { return rows_; }

  // "path:<header line>: expected ..., found ..." for header-level problems found by
  // the caller (e.g. both quaternion sets present).
  std::string HeaderError(const std::string& expected, const std::string& found) const;

 private:
  friend class CsvRow;
  std::string path_;
  int header_line_ = 0;
  std::map<std::string, int> index_;  // column name -> field index
  std::vector<CsvRow> rows_;
};

// "'text'" for messages: control bytes escaped as \xNN, long text shortened, so that an
// error stays one readable line whatever the input was.
std::string Quote(std::string_view text);

// Checks that `text` is UTF-8 without control characters, NUL bytes or quotes. On
// failure returns false and sets *expected_found to "expected ..., found ...".
bool CheckText(std::string_view text, std::string* expected_found);

// Path of `file` inside `dir` ("dir/file", no doubled slash).
std::string JoinPath(const std::string& dir, const std::string& file);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_CSV_TABLE_H_
