// The checks mirror CsvTable/CsvRow: whatever passes here reads back identically.
#include "io/csv_writer.h"

#include <cmath>
#include <utility>

#include "io/csv_table.h"
#include "io/number_format.h"
#include "io/output_dir.h"

namespace boresight::io {

CsvWriter::CsvWriter(std::string file_label, std::vector<std::string> columns)
    : file_label_(CommittedName(file_label)), columns_(std::move(columns)) {
  for (size_t i = 0; i < columns_.size(); ++i)
    content_ += (i == 0 ? "" : ",") + columns_[i];
  content_ += "\n";
}

void CsvWriter::Fail(const std::string& expected, const std::string& found) {
  if (!error_.empty()) return;
  const size_t column = row_.size() < columns_.size() ? row_.size() : columns_.size() - 1;
  error_ = file_label_ + ": row " + std::to_string(rows_written_ + 1) + ": column " +
           columns_[column] + ": expected " + expected + ", found " + found;
}

void CsvWriter::Add(const std::string& field) { row_.push_back(field); }

void CsvWriter::Text(const std::string& text) {
  std::string why;
  if (!CheckText(text, &why)) {
    Fail(why.substr(std::string("expected ").size()), "it in " + Quote(text));
  } else if (text.find(',') != std::string::npos) {
    Fail("text without commas (the format has no quoting)", Quote(text));
  } else if (row_.empty() && !text.empty() && text.front() == '#') {
    // A row whose first field starts with '#' would read back as a comment.
    Fail("a first field not starting with '#'", Quote(text));
  }
  Add(text);
}

void CsvWriter::Id(const std::string& id) {
  if (id.empty()) {
    Fail("an id", "an empty one");
  } else if (id.front() == ' ' || id.back() == ' ') {
    Fail("an id without leading or trailing spaces", Quote(id));
  }
  Text(id);
}

void CsvWriter::Number(double value) {
  if (!std::isfinite(value)) Fail("a finite number", FormatNumber(value));
  Add(FormatNumber(value));
}

void CsvWriter::OptionalNumber(const std::optional<double>& value) {
  if (value.has_value()) {
    Number(*value);
  } else {
    Empty();
  }
}

void CsvWriter::Integer(long long value) { Add(std::to_string(value)); }

void CsvWriter::Empty() { Add(""); }

void CsvWriter::EndRow() {
  if (row_.size() != columns_.size() && error_.empty()) {
    error_ = file_label_ + ": row " + std::to_string(rows_written_ + 1) + ": expected " +
             std::to_string(columns_.size()) + " fields, found " +
             std::to_string(row_.size()) + " (a bug in the writer)";
  }
  for (size_t i = 0; i < row_.size(); ++i) content_ += (i == 0 ? "" : ",") + row_[i];
  content_ += "\n";
  row_.clear();
  ++rows_written_;
}

}  // namespace boresight::io
