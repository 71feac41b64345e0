// A neutral buffer of geometry and data for visualisation. Components fill it; the VTK
// writer (the only translation unit that includes VTK) turns it into a .vtu frame.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace slidebeam {

class System;
struct Eval;

class Drawing {
 public:
  enum class CellType { Vertex = 1, Line = 3, PolyLine = 4, Polygon = 7 };
  struct Array {
    int components = 1;
    std::vector<double> data;
  };

  /// Adds a point at (x, y) [m] in the global frame; returns its index.
  int addPoint(double x, double y);
  /// Adds a cell on existing points; returns its index.
  int addCell(CellType type, std::initializer_list<int> points);
  int addCell(CellType type, const std::vector<int>& points);
  /// Point and cell data by handle: look an array up once, then set values (all arrays
  /// default to 0 where not set).
  Array* pointArray(const std::string& name, int components) { return handle(pointData_, name, components); }
  Array* cellArray(const std::string& name, int components) { return handle(cellData_, name, components); }
  static void set(Array* a, int i, std::initializer_list<double> v);

  int numPoints() const { return static_cast<int>(x_.size()); }
  int numCells() const { return static_cast<int>(cellType_.size()); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<CellType>& cellTypes() const { return cellType_; }
  /// Points of cell c: connectivity()[cellOffsets()[c] .. cellOffsets()[c+1]).
  const std::vector<int>& connectivity() const { return conn_; }
  const std::vector<int>& cellOffsets() const { return offsets_; }
  /// Arrays padded with zeros to the current point/cell counts.
  std::map<std::string, Array> pointArrays() const { return padded(pointData_, numPoints()); }
  std::map<std::string, Array> cellArrays() const { return padded(cellData_, numCells()); }

 private:
  static Array* handle(std::map<std::string, Array>& m, const std::string& name, int components);
  static std::map<std::string, Array> padded(const std::map<std::string, Array>& m, int n);
  std::vector<double> x_, y_;
  std::vector<CellType> cellType_;
  std::vector<int> conn_, offsets_{0};
  std::map<std::string, Array> pointData_, cellData_;
};

/// Draws every component of `sys` at e into d; point and cell data "object" hold the
/// component's number.
void drawSystem(const System& sys, const Eval& e, Drawing& d);

}  // namespace slidebeam
