// Parser choice: a small strict tokenizer of our own, not Debian's libfccp (Fast C++ CSV
// Parser). We evaluated fccp: its CSVReader needs the column count at compile time
// (our files have optional columns, the _ie/_je alternative and any number of extra_*),
// its float parser is not correctly rounded (round trips would not be exact) and its
// exceptions carry messages not in our "path:line: expected ..., found ..." form. Its
// LineReader alone would only split lines, and it returns NUL-terminated char* lines,
// so a NUL byte silently truncates a line (we must report it), it allocates a 48 MB
// buffer per file and truncates file names to 255 characters. Image-set files are
// small, so we read each file whole and split it here in a few dozen lines.
#include "io/csv_table.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace boresight::io {
namespace {

// Length of the UTF-8 sequence starting at s[i], or 0 if it is invalid (overlong
// forms, surrogates and code points above U+10FFFF are invalid, per RFC 3629).
size_t Utf8SequenceLength(std::string_view s, size_t i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  size_t n;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

std::string HexByte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "0x%02X", c);
  return buf;
}

enum class NumberStatus { kOk, kNotANumber, kNonFinite, kOutOfRange };

NumberStatus ParseDouble(std::string_view s, double* value) {
  // One leading '+' is accepted (spreadsheets write it); "+-1" and "++1" are not.
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  if (s.empty()) return NumberStatus::kNotANumber;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ptr != s.data() + s.size()) return NumberStatus::kNotANumber;
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  if (ec != std::errc()) return NumberStatus::kNotANumber;
  if (!std::isfinite(v)) return NumberStatus::kNonFinite;
  *value = v;
  return NumberStatus::kOk;
}

// The rule's suffix of an expected-number message, appended to its noun as in
// std::string("a number") + RuleText(rule). Not "a number" + std::string: GCC 12 at -O3
// in C++20 may flag that operator+'s inlined insert with a false -Warray-bounds (it did
// with the precompiled headers, cmake/BoresightPrecompiledHeaders.cmake; the same known
// false positive as googletest issue #4108), and -Werror makes it an error.
const char* RuleText(NumberRule rule) {
  switch (rule) {
    case NumberRule::kAny: return "";
    case NumberRule::kPositive: return " > 0";
    case NumberRule::kNonNegative: return " >= 0";
  }
  return "";
}

std::vector<std::string> SplitFields(std::string_view line) {
  std::vector<std::string> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.emplace_back(line.substr(start));
      return fields;
    }
    fields.emplace_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

bool IsBlank(std::string_view line) {
  return line.find_first_not_of(" \t") == std::string_view::npos;
}

}  // namespace

std::string Quote(std::string_view text) {
  constexpr size_t kMaxShown = 60;
  std::string out = "'";
  for (size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7F) {
      out += "\\x" + HexByte(c).substr(2);
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > kMaxShown) out += "...";
  return out + "'";
}

bool CheckText(std::string_view text, std::string* expected_found) {
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == 0) {
      *expected_found = "expected text, found a NUL byte at offset " + std::to_string(i) +
                        " (binary data?)";
      return false;
    }
    if (c < 0x20 || c == 0x7F) {
      *expected_found = "expected text without control characters, found byte " +
                        HexByte(c) + " at offset " + std::to_string(i);
      return false;
    }
    if (c == '"') {
      *expected_found = "expected a field without quotes (the format has no quoting), "
                        "found " + Quote(text);
      return false;
    }
    const size_t n = Utf8SequenceLength(text, i);
    if (n == 0) {
      *expected_found = "expected UTF-8 text, found byte " + HexByte(c) + " at offset " +
                        std::to_string(i);
      return false;
    }
    i += n;
  }
  return true;
}

std::string JoinPath(const std::string& dir, const std::string& file) {
  if (dir.empty()) return file;
  if (dir.back() == '/') return dir + file;
  return dir + "/" + file;
}

// ---------------------------------------------------------------------------- CsvRow

std::string_view CsvRow::Text(const std::string& column) const {
  const auto it = table_->index_.find(column);
  if (it == table_->index_.end()) return {};
  return fields_[it->second];
}

std::string CsvRow::ColumnError(const std::string& column, const std::string& expected,
                                const std::string& found) const {
  return table_->path_ + ":" + std::to_string(line_) + ": column " + column +
         ": expected " + expected + ", found " + found;
}

std::string CsvRow::ColumnMessage(const std::string& column,
                                  const std::string& message) const {
  return table_->path_ + ":" + std::to_string(line_) + ": column " + column + ": " + message;
}

std::string CsvRow::RowError(const std::string& expected, const std::string& found) const {
  return table_->path_ + ":" + std::to_string(line_) + ": expected " + expected +
         ", found " + found;
}

bool CsvRow::Id(const std::string& column, std::string* id, std::string* error) const {
  const std::string_view text = Text(column);
  if (text.empty()) {
    *error = ColumnError(column, "an id", "an empty field");
    return false;
  }
  if (text.front() == ' ' || text.back() == ' ') {
    *error = ColumnError(column, "an id without leading or trailing spaces", Quote(text));
    return false;
  }
  *id = std::string(text);
  return true;
}

bool CsvRow::Number(const std::string& column, NumberRule rule, double* value,
                    std::string* error) const {
  const std::string_view text = Text(column);
  const std::string what = std::string("a number") + RuleText(rule);
  if (text.empty()) {
    *error = ColumnError(column, what, "an empty field");
    return false;
  }
  double v = 0.0;
  switch (ParseDouble(text, &v)) {
    case NumberStatus::kOk: break;
    case NumberStatus::kNotANumber:
      *error = ColumnError(column, what, Quote(text));
      return false;
    case NumberStatus::kNonFinite:
      *error = ColumnError(column, std::string("a finite number") + RuleText(rule),
                           Quote(text));
      return false;
    case NumberStatus::kOutOfRange:
      *error = ColumnError(column, what + " within double range", Quote(text));
      return false;
  }
  if ((rule == NumberRule::kPositive && !(v > 0.0)) ||
      (rule == NumberRule::kNonNegative && !(v >= 0.0))) {
    *error = ColumnError(column, what, Quote(text));
    return false;
  }
  *value = v;
  return true;
}

bool CsvRow::OptionalNumber(const std::string& column, NumberRule rule,
                            std::optional<double>* value, std::string* error) const {
  if (Text(column).empty()) {
    value->reset();
    return true;
  }
  double v = 0.0;
  if (!Number(column, rule, &v, error)) return false;
  *value = v;
  return true;
}

bool CsvRow::PositiveInt(const std::string& column, int* value, std::string* error) const {
  std::string_view text = Text(column);
  const std::string what = "an integer > 0";
  if (text.empty()) {
    *error = ColumnError(column, what, "an empty field");
    return false;
  }
  std::string_view digits = text;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
  int v = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec != std::errc() || ptr != digits.data() + digits.size() || v <= 0) {
    *error = ColumnError(column, what, Quote(text));
    return false;
  }
  *value = v;
  return true;
}

// -------------------------------------------------------------------------- CsvTable

std::string CsvTable::HeaderError(const std::string& expected,
                                  const std::string& found) const {
  return path_ + ":" + std::to_string(header_line_) + ": expected " + expected +
         ", found " + found;
}

bool CsvTable::Read(const std::string& path, const CsvSchema& schema, std::string* error) {
  path_ = path;
  header_line_ = 0;
  index_.clear();
  rows_.clear();

  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    *error = path + ": expected file " + schema.file_label + ", found nothing";
    return false;
  }
  if (!std::filesystem::is_regular_file(status)) {
    *error = path + ": expected a regular file " + schema.file_label +
             ", found a directory or special file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open()) {
    *error = path + ": expected a readable file, found " + std::strerror(errno);
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (!in.good() && !in.eof()) {
    *error = path + ": expected a readable file, found " + std::strerror(errno);
    return false;
  }
  std::string content = buffer.str();
  // A UTF-8 byte-order mark (spreadsheet exports write one) carries no data.
  if (content.rfind("\xEF\xBB\xBF", 0) == 0) content.erase(0, 3);

  std::vector<std::string> header;
  size_t pos = 0;
  int line_number = 0;
  while (pos < content.size()) {
    size_t end = content.find('\n', pos);
    if (end == std::string::npos) end = content.size();
    std::string_view line(content.data() + pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (IsBlank(line) || line.front() == '#') continue;

    // Built only for a message: a million-row file would otherwise make a million.
    const auto where = [&]() { return path + ":" + std::to_string(line_number) + ": "; };
    if (header_line_ == 0) {
      header_line_ = line_number;
      if (line.find(',') == std::string_view::npos) {
        for (const auto& [sep, name] : {std::pair{';', "';'"}, std::pair{'\t', "tab"}}) {
          if (line.find(sep) != std::string_view::npos) {
            *error = where() + "expected comma-separated columns, found " + name +
                     " separators";
            return false;
          }
        }
      }
      header = SplitFields(line);
      for (size_t i = 0; i < header.size(); ++i) {
        const std::string& name = header[i];
        std::string why;
        if (!CheckText(name, &why)) {
          *error = where() + "header field " + std::to_string(i + 1) + ": " + why;
          return false;
        }
        if (name.empty()) {
          *error = where() + "expected a column name in header field " +
                   std::to_string(i + 1) + ", found an empty field";
          return false;
        }
        bool known = false;
        for (const auto* list : {&schema.required, &schema.optional})
          for (const std::string& c : *list) known = known || c == name;
        // An extra_* column is ignored by design, unless the schema names it (one the
        // tool itself writes for its own reader, as theta_model.csv's extra_t0_utc).
        if (!known && name.rfind("extra_", 0) == 0) continue;
        if (!known) {
          std::string columns;
          for (const auto* list : {&schema.required, &schema.optional})
            for (const std::string& c : *list) columns += (columns.empty() ? "" : ", ") + c;
          *error = where() + "column " + name + ": expected a column of " +
                   schema.file_label + " (" + columns + ") or one named extra_*, found " +
                   Quote(name);
          return false;
        }
        if (!index_.emplace(name, static_cast<int>(i)).second) {
          *error = where() + "column " + name +
                   ": expected each column once, found it "
                   "again in header field " +
                   std::to_string(i + 1);
          return false;
        }
      }
      for (const std::string& c : schema.required) {
        if (!index_.count(c)) {
          *error = where() + "expected column " + c + ", found no such column";
          return false;
        }
      }
      continue;
    }

    CsvRow row;
    row.table_ = this;
    row.line_ = line_number;
    row.fields_ = SplitFields(line);
    if (row.fields_.size() != header.size()) {
      std::string found = std::to_string(row.fields_.size());
      if (row.fields_.size() < header.size() && line.find(';') != std::string_view::npos)
        found += " (';' is not a separator)";
      *error = where() + "expected " + std::to_string(header.size()) +
               " comma-separated fields as in the header, found " + found;
      return false;
    }
    for (size_t i = 0; i < header.size(); ++i) {
      std::string why;
      if (!CheckText(row.fields_[i], &why)) {
        *error = where() + "column " + header[i] + ": " + why;
        return false;
      }
    }
    rows_.push_back(std::move(row));
  }
  if (header_line_ == 0) {
    *error = line_number == 0
                 ? path + ": expected a header row, found an empty file"
                 : path + ":" + std::to_string(line_number) +
                       ": expected a header row, found only comments and blank lines";
    return false;
  }
  return true;
}

}  // namespace boresight::io
