#include "output/drawing.h"

#include "core/system.h"

#include "core/errors.h"

namespace slidebeam {

int Drawing::addPoint(double x, double y) {
  x_.push_back(x);
  y_.push_back(y);
  return numPoints() - 1;
}

int Drawing::addCell(CellType type, const std::vector<int>& points) {
  for (int p : points) require(p >= 0 && p < numPoints(), "Drawing::addCell: bad point index");
  cellType_.push_back(type);
  conn_.insert(conn_.end(), points.begin(), points.end());
  offsets_.push_back(static_cast<int>(conn_.size()));
  return numCells() - 1;
}

int Drawing::addCell(CellType type, std::initializer_list<int> points) {
  return addCell(type, std::vector<int>(points));
}

Drawing::Array* Drawing::handle(std::map<std::string, Array>& m, const std::string& name, int components) {
  auto [it, inserted] = m.try_emplace(name);
  Array& a = it->second;
  if (inserted || a.data.empty()) a.components = components;
  require(a.components == components, "Drawing: array '" + name + "' component count mismatch");
  return &a;
}

void Drawing::set(Array* a, int i, std::initializer_list<double> v) {
  const int nc = a->components;
  require(static_cast<int>(v.size()) == nc, "Drawing: wrong number of components");
  if (static_cast<int>(a->data.size()) < (i + 1) * nc) a->data.resize((i + 1) * nc, 0.0);
  std::copy(v.begin(), v.end(), a->data.begin() + static_cast<std::ptrdiff_t>(i) * nc);
}

std::map<std::string, Drawing::Array> Drawing::padded(const std::map<std::string, Array>& m, int n) {
  auto r = m;
  for (auto& [name, a] : r) a.data.resize(static_cast<std::size_t>(n) * a.components, 0.0);
  return r;
}

void drawSystem(const System& sys, const Eval& e, Drawing& d) {
  const auto& comps = sys.components();
  for (std::size_t k = 0; k < comps.size(); ++k) {
    const int firstCell = d.numCells(), firstPoint = d.numPoints();
    comps[k]->draw(e, d);
    Drawing::Array *oc = d.cellArray("object", 1), *op = d.pointArray("object", 1);
    for (int c = firstCell; c < d.numCells(); ++c) Drawing::set(oc, c, {static_cast<double>(k)});
    for (int p = firstPoint; p < d.numPoints(); ++p) Drawing::set(op, p, {static_cast<double>(k)});
  }
}

}  // namespace slidebeam
