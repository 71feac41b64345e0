#include "output/csv_writer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/errors.h"

namespace slidebeam {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns, const std::string& first)
    : path_(path), ncol_(columns.size()) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw InputError("cannot write '" + path + "': " + std::strerror(errno));
  // A buffer that holds a whole row (at most 20 characters per value): each row then
  // reaches the file in one write() at its flush, so a process ended between system calls
  // (a signal's exit inside a step, apps/stop_signal.h) never leaves a torn row.
  std::setvbuf(f_, nullptr, _IOFBF, std::max<std::size_t>(BUFSIZ, 24 * (columns.size() + 1)));
  std::fputs(csvField(first).c_str(), f_);
  for (const auto& c : columns) std::fprintf(f_, ",%s", c.c_str());
  std::fputc('\n', f_);
  std::fflush(f_);
}

CsvWriter::~CsvWriter() {
  if (f_) std::fclose(f_);
}

void CsvWriter::row(double t, const std::vector<double>& values) {
  if (values.size() != ncol_) throw std::logic_error("CsvWriter::row: wrong number of values");
  std::fprintf(f_, "%.12g", t);
  for (double v : values) {
    if (std::isfinite(v))
      std::fprintf(f_, ",%.12g", v);
    else
      std::fputc(',', f_);
  }
  std::fputc('\n', f_);
  if (std::fflush(f_) != 0 || std::ferror(f_))
    throw std::runtime_error("writing '" + path_ + "' failed: " + std::strerror(errno));
  ++rows_;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string r = "\"";
  for (char c : s) {
    if (c == '"')
      r += "\"\"";
    else if (c == '\n' || c == '\r')
      r += ' ';
    else
      r += c;
  }
  return r + "\"";
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        cur += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        cur += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      f.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  f.push_back(cur);
  return f;
}

}  // namespace slidebeam
