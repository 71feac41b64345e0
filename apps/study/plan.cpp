#include "apps/study/plan.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "core/errors.h"

namespace slidebeam::study {
namespace {

std::string format(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.15g", x);
  return b;
}

double number(const std::string& s, const std::string& spec) {
  char* e = nullptr;
  const double v = std::strtod(s.c_str(), &e);
  if (s.empty() || *e != '\0' || !std::isfinite(v))
    throw InputError("--vary " + spec + ": '" + s + "' is not a number");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::stringstream ss(s);
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

// One axis: names and a list of value tuples.
struct Axis {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
};

Axis tableAxis(const std::string& path, const std::string& spec) {
  std::ifstream f(path);
  if (!f) throw InputError("--vary " + spec + ": cannot read '" + path + "'");
  Axis a;
  std::string line;
  if (!std::getline(f, line)) throw InputError("--vary " + spec + ": '" + path + "' is empty");
  a.names = split(line, ',');
  int lineNo = 1;
  while (std::getline(f, line)) {
    ++lineNo;
    if (line.empty()) continue;
    auto row = split(line, ',');
    if (row.size() != a.names.size())
      throw InputError(path + ":" + std::to_string(lineNo) + ": " + std::to_string(row.size()) + " values for " +
                       std::to_string(a.names.size()) + " parameters");
    a.rows.push_back(row);
  }
  if (a.rows.empty()) throw InputError("--vary " + spec + ": '" + path + "' has no rows");
  return a;
}

}  // namespace

Plan makePlan(const std::vector<std::string>& vary, int samples, unsigned long seed, long maxRuns) {
  std::vector<Axis> axes;
  Axis random;
  std::vector<std::pair<double, double>> ranges;
  for (const std::string& spec : vary) {
    if (!spec.empty() && spec[0] == '@') {
      axes.push_back(tableAxis(spec.substr(1), spec));
      continue;
    }
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw InputError("--vary " + spec + ": expected NAME=SPEC (a:b:step, x,y,z, random(lo,hi)) or @FILE.csv");
    const std::string name = spec.substr(0, eq), v = spec.substr(eq + 1);
    if (v.rfind("random(", 0) == 0 && v.back() == ')') {
      const auto lohi = split(v.substr(7, v.size() - 8), ',');
      if (lohi.size() != 2) throw InputError("--vary " + spec + ": write random(lo,hi)");
      const double lo = number(lohi[0], spec), hi = number(lohi[1], spec);
      if (!(hi > lo)) throw InputError("--vary " + spec + ": the range must have hi > lo");
      random.names.push_back(name);
      ranges.emplace_back(lo, hi);
      continue;
    }
    Axis a;
    a.names = {name};
    const auto colon = split(v, ':');
    if (colon.size() == 3) {
      const double lo = number(colon[0], spec), hi = number(colon[1], spec), step = number(colon[2], spec);
      if (!(step > 0) || hi < lo) throw InputError("--vary " + spec + ": a grid a:b:step needs b >= a and step > 0");
      const double count = std::floor((hi - lo) / step * (1 + 1e-12) + 1e-9) + 1;
      if (count > static_cast<double>(maxRuns))
        throw InputError("--vary " + spec + ": more than " + std::to_string(maxRuns) + " values");
      for (long i = 0; i < static_cast<long>(count); ++i)
        a.rows.push_back({format(lo + static_cast<double>(i) * step)});
    } else if (colon.size() == 1) {
      for (const auto& item : split(v, ',')) {
        if (item.empty()) throw InputError("--vary " + spec + ": an empty value in the list");
        a.rows.push_back({item});
      }
    } else {
      throw InputError("--vary " + spec + ": a grid is written a:b:step");
    }
    axes.push_back(a);
  }
  if (!random.names.empty()) {
    if (samples <= 0) throw InputError("--vary ...=random(lo,hi) needs --samples N");
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int s = 0; s < samples; ++s) {
      std::vector<std::string> row;
      for (const auto& [lo, hi] : ranges) row.push_back(format(lo + (hi - lo) * u(gen)));
      random.rows.push_back(row);
    }
    axes.push_back(random);
  } else if (samples > 0) {
    throw InputError("--samples is given but no parameter is random(lo,hi)");
  }
  Plan p;
  double total = 1;
  for (const Axis& a : axes) {
    for (const auto& n : a.names) {
      for (const auto& m : p.names)
        if (m == n) throw InputError("--vary: parameter '" + n + "' is varied twice");
      p.names.push_back(n);
    }
    total *= static_cast<double>(a.rows.size());
  }
  if (total > static_cast<double>(maxRuns))
    throw InputError("the study has " + format(total) + " runs, more than " + std::to_string(maxRuns));
  p.values.assign(1, {});
  for (const Axis& a : axes) {  // the product, last axis fastest
    std::vector<std::vector<std::string>> next;
    for (const auto& prefix : p.values)
      for (const auto& row : a.rows) {
        auto r = prefix;
        r.insert(r.end(), row.begin(), row.end());
        next.push_back(std::move(r));
      }
    p.values = std::move(next);
  }
  if (axes.empty()) p.values.assign(1, {});  // no --vary: one run
  return p;
}

}  // namespace slidebeam::study
