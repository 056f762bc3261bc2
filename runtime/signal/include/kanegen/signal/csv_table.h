// Reading time-series CSV files for the spectral tools: a header row, `time` (s) first, then one
// column per signal, as `kanegen simulate` writes them. Errors are std::runtime_error with
// messages of the form "file:line: what is wrong".
#ifndef KANEGEN_SIGNAL_CSV_TABLE_H
#define KANEGEN_SIGNAL_CSV_TABLE_H

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace kanegen::signal {

struct CsvTable {
  std::string source;               // file name, for messages
  std::vector<std::string> names;   // (ncolumns) header names, names[0] == "time"
  std::vector<std::vector<double>> columns;  // (ncolumns) x (nrows) values, columns[0] = time (s)
  std::vector<std::size_t> row_line;         // (nrows) line in the file of each row (1-based)

  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  // index of the column called `name`; throws std::runtime_error naming the columns there are
  std::size_t column_index(const std::string& name) const;
  const std::vector<double>& column(const std::string& name) const {
    return columns[column_index(name)];
  }
};

// parse CSV text: comma-separated, first non-empty line the header (first name `time`), every
// further non-empty line a row of finite numbers with as many fields as the header. Blank lines
// are skipped, CR LF accepted, spaces around fields and double quotes around names ignored.
// Needs >= 2 rows. `source` names the text in messages.
CsvTable parse_csv_table(std::istream& in, const std::string& source);

// parse_csv_table of a file; throws std::runtime_error if it cannot be opened
CsvTable read_csv_table(const std::string& path);

// sampling rate 1/dt (Hz) of the table's time column, which must increase by a constant step
// dt: every t_i within 1 % of dt of t_0 + i dt. Throws std::runtime_error "file:line: ..." at
// the first row that breaks it.
double uniform_sampling_rate_hz(const CsvTable& table);

// first row whose time is >= time_s (to within 1 % of the sampling interval); throws
// std::runtime_error if time_s is after the last row
std::size_t first_row_at_or_after(const CsvTable& table, double time_s);

}  // namespace kanegen::signal

#endif
