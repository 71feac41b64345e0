#include "output/csv_reader.h"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>

#include "core/errors.h"
#include "output/csv_writer.h"

namespace slidebeam {
namespace {

double cellValue(const std::string& cell) {
  if (cell.empty()) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return *end == '\0' ? v : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t j = 0; j < header.size(); ++j)
    if (header[j] == name) return static_cast<int>(j);
  return -1;
}

CsvTable readCsvTable(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError("cannot read " + path);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  CsvTable t;
  std::size_t pos = 0;
  long lineNo = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {  // the last line has no line end
      t.torn = lineNo > 0;
      if (lineNo > 0) break;
    }
    std::string line = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lineNo == 1) {
      t.header = splitCsvLine(line);
      continue;
    }
    const std::vector<std::string> cells = splitCsvLine(line);
    if (cells.size() > t.header.size())
      throw InputError(path + ":" + std::to_string(lineNo) + ": " + std::to_string(cells.size()) +
                       " cells, the header has " + std::to_string(t.header.size()));
    std::vector<double> r(t.header.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t j = 0; j < cells.size(); ++j) r[j] = cellValue(cells[j]);
    t.rows.push_back(std::move(r));
  }
  if (t.header.empty() || (t.header.size() == 1 && t.header[0].empty())) throw InputError(path + ": empty");
  return t;
}

}  // namespace slidebeam
