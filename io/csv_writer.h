// Builds the text of one CSV file for the writer: a header row, then rows of fields,
// each checked so that the strict reader reads back exactly what was written (ids must
// be readable text without commas, quotes or surrounding spaces; numbers finite). The
// first problem is kept and reported as "file: row n: column c: expected ..., found ...",
// the file named as committed (out/points.csv, never the temporary out.tmp-PID/).
#ifndef BORESIGHT_IO_CSV_WRITER_H_
#define BORESIGHT_IO_CSV_WRITER_H_

#include <optional>
#include <string>
#include <vector>

namespace boresight::io {

class CsvWriter {
 public:
  CsvWriter(std::string file_label, std::vector<std::string> columns);

  // Fields of the current row, in column order; EndRow() closes it.
  void Id(const std::string& id);
  void Text(const std::string& text);  // like Id, but may be any readable text
  void Number(double value);
  void OptionalNumber(const std::optional<double>& value);  // nullopt: empty field
  void Integer(long long value);
  void Empty();
  void EndRow();

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const std::string& content() const { return content_; }

 private:
  void Add(const std::string& field);
  void Fail(const std::string& expected, const std::string& found);

  std::string file_label_;
  std::vector<std::string> columns_;
  std::string content_;
  std::vector<std::string> row_;
  int rows_written_ = 0;
  std::string error_;
};

}  // namespace boresight::io

#endif  // BORESIGHT_IO_CSV_WRITER_H_
