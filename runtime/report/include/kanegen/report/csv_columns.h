// kanegen report: a CSV file of numbers by column, as kanegen writes them (timeseries.csv,
// comparison.csv, convergence.csv, spectra): a header row of unique names, then rows of numbers.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace kanegen::report {

struct CsvColumns {
  std::vector<std::string> names;            // (ncolumns) the header's names
  std::vector<std::vector<double>> columns;  // (ncolumns) x (nrows); "nan", "inf" as read

  std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  // the column called name, or nullptr
  const std::vector<double>* find(const std::string& name) const;
};

// the text of a CSV file (source names it in messages); throws std::runtime_error
// "source:line:col: what" at an empty header, a repeated name, a field that is not a number, or a
// row with a different number of fields from the header
CsvColumns parse_csv_columns(const std::string& text, const std::string& source);

// parse_csv_columns of a file; std::runtime_error "path: cannot read" when it cannot be opened
CsvColumns read_csv_columns(const std::string& path);

}  // namespace kanegen::report
