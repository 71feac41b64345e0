#include "output/csv_writer.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/errors.h"

namespace slidebeam {

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), ncol_(columns.size()) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw InputError("cannot write '" + path + "': " + std::strerror(errno));
  std::fputs("t", f_);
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

}  // namespace slidebeam
