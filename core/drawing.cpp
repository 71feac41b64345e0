#include "core/drawing.h"

#include "core/errors.h"

namespace slidebeam {

int Drawing::addPoint(double x, double y) {
  x_.push_back(x);
  y_.push_back(y);
  return numPoints() - 1;
}

int Drawing::addCell(CellType type, std::vector<int> points) {
  for (int p : points) require(p >= 0 && p < numPoints(), "Drawing::addCell: bad point index");
  cellType_.push_back(type);
  cells_.push_back(std::move(points));
  return numCells() - 1;
}

void Drawing::set(std::map<std::string, Array>& m, const std::string& name, int i,
                  std::initializer_list<double> v) {
  Array& a = m[name];
  const int nc = static_cast<int>(v.size());
  if (a.data.empty()) a.components = nc;
  require(a.components == nc, "Drawing: array '" + name + "' component count mismatch");
  if (static_cast<int>(a.data.size()) < (i + 1) * nc) a.data.resize((i + 1) * nc, 0.0);
  std::copy(v.begin(), v.end(), a.data.begin() + i * nc);
}

void Drawing::setPoint(const std::string& array, int point, std::initializer_list<double> v) {
  set(pointData_, array, point, v);
}
void Drawing::setCell(const std::string& array, int cell, std::initializer_list<double> v) {
  set(cellData_, array, cell, v);
}

std::map<std::string, Drawing::Array> Drawing::padded(const std::map<std::string, Array>& m, int n) {
  auto r = m;
  for (auto& [name, a] : r) a.data.resize(static_cast<std::size_t>(n) * a.components, 0.0);
  return r;
}

}  // namespace slidebeam
