#include "core/expression.h"

#include <muParser.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace slidebeam {
namespace {

// Conveniences for time functions (documented in docs/scene-format.md).
// Arguments are checked at every evaluation, so a wrong one surfaces when the expression
// is compiled (it is evaluated once then), not when a run reaches it.
double clamp01(double s) { return std::min(1.0, std::max(0.0, s)); }
double stepFn(double t, double t0) { return t >= t0 ? 1.0 : 0.0; }
double rampArgument(const char* name, double t, double t0, double t1) {
  if (!(t1 > t0))
    throw mu::ParserError(std::string(name) + "(t, t0, t1) needs t1 > t0 (got t0 = " + exactNumber(t0) +
                          ", t1 = " + exactNumber(t1) + "; use step(t, t0) for a jump)");
  return clamp01((t - t0) / (t1 - t0));
}
double rampFn(double t, double t0, double t1) { return rampArgument("ramp", t, t0, t1); }
double cosrampFn(double t, double t0, double t1) {
  return 0.5 * (1.0 - std::cos(M_PI * rampArgument("cosramp", t, t0, t1)));
}
// piecewise(t, t0, v0, t1, v1, ...): linear interpolation, constant outside.
double piecewiseFn(const double* a, int n) {
  if (n < 3 || n % 2 == 0) throw mu::ParserError("piecewise(t, t0, v0, t1, v1, ...) needs an odd count >= 3");
  const double t = a[0];
  const int pts = (n - 1) / 2;
  for (int i = 1; i < pts; ++i)  // all of them, whatever t is
    if (!(a[2 * i + 1] >= a[2 * i - 1]))
      throw mu::ParserError("piecewise: the times must not decrease (time " + std::to_string(i + 1) + " is " +
                            exactNumber(a[2 * i + 1]) + ", after " + exactNumber(a[2 * i - 1]) + ")");
  if (t <= a[1]) return a[2];
  for (int i = 1; i < pts; ++i) {
    const double ta = a[2 * i - 1], tb = a[2 * i + 1];
    if (t <= tb) return a[2 * i] + (a[2 * i + 2] - a[2 * i]) * (t - ta) / (tb - ta);
  }
  return a[2 * pts];
}

void defineCommon(mu::Parser& p) {
  p.DefineConst("pi", M_PI);
  p.DefineFun("step", stepFn);
  p.DefineFun("ramp", rampFn);
  p.DefineFun("cosramp", cosrampFn);
  p.DefineFun("piecewise", piecewiseFn);
  p.DefineFun("ceil", static_cast<double (*)(double)>(std::ceil));
  p.DefineFun("floor", static_cast<double (*)(double)>(std::floor));
  p.DefineFun("round", static_cast<double (*)(double)>(std::round));
}

bool validName(const std::string& n) {
  if (n.empty() || !(std::isalpha(static_cast<unsigned char>(n[0])) || n[0] == '_')) return false;
  return std::all_of(n.begin(), n.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

}  // namespace

void ParameterSet::set(const std::string& name, double value) {
  if (!validName(name)) throw InputError("invalid parameter name '" + name + "'");
  if (name == "pi" || name == "t" || name == "xi") throw InputError("parameter name '" + name + "' is reserved");
  values_[name] = value;
}

double ParameterSet::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw InputError("unknown parameter '" + name + "'");
  return it->second;
}

namespace {

// muparser reads "a,b" at the top level as a list whose value is b: "-1,5" would be 5.
// A comma is allowed only between the arguments of a function.
void rejectTopLevelComma(const std::string& text) {
  int depth = 0;
  for (char c : text) {
    if (c == '(')
      ++depth;
    else if (c == ')')
      --depth;
    else if (c == ',' && depth <= 0)
      throw InputError("'" + shortText(text) +
                       "': a comma is not a decimal separator (write 1.5) and separates only the arguments of a "
                       "function");
  }
}

}  // namespace

std::string exactNumber(double x) {
  char b[40];
  for (int p = 6; p <= 17; ++p) {
    std::snprintf(b, sizeof b, "%.*g", p, x);
    if (std::strtod(b, nullptr) == x) break;
  }
  return b;
}

std::string shortText(const std::string& text) {
  return text.size() <= 120 ? text : text.substr(0, 100) + "... (" + std::to_string(text.size()) + " characters)";
}

Expression::Expression(const std::string& text, const ParameterSet& params, const std::vector<std::string>& variables)
    : text_(text),
      parser_(std::make_unique<mu::Parser>()),
      vars_(variables.size(), 0.0),
      uses_(variables.size(), false) {
  rejectTopLevelComma(text);
  try {
    defineCommon(*parser_);
    for (const auto& [name, value] : params.values()) parser_->DefineConst(name, value);
    for (std::size_t i = 0; i < variables.size(); ++i) parser_->DefineVar(variables[i], &vars_[i]);
    parser_->SetExpr(text);
    // Compile now so that syntax errors and unknown names surface at load time.
    const auto used = parser_->GetUsedVar();
    for (std::size_t i = 0; i < variables.size(); ++i) uses_[i] = used.count(variables[i]) != 0;
    parser_->Eval();
  } catch (mu::ParserError& e) {
    std::string msg = e.GetMsg();
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN || e.GetCode() == mu::ecUNEXPECTED_VAR) {
      std::vector<std::string> names;
      for (const auto& kv : params.values()) names.push_back(kv.first);
      for (const auto& v : variables) names.push_back(v);
      std::string tok = e.GetToken();
      msg = "unknown name '" + tok + "'";
      // muparser reads a number too large for a double as a name: say what it is.
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      if (!tok.empty() && *end == '\0' && !std::isfinite(v)) msg = "'" + tok + "' is too large for a number";
      std::string near = nearestName(tok, names);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    }
    throw InputError("expression '" + shortText(text) + "': " + msg);
  }
}

Expression::~Expression() = default;

double Expression::operator()(const std::vector<double>& values) const {
  require(values.size() <= vars_.size(), "Expression: more values than variables");
  std::copy(values.begin(), values.end(), vars_.begin());
  double v;
  try {
    v = parser_->Eval();
  } catch (mu::ParserError& e) {
    throw InputError("expression '" + shortText(text_) + "': " + e.GetMsg());
  }
  if (!std::isfinite(v)) throw InputError("expression '" + shortText(text_) + "' is not finite");
  return v;
}

bool Expression::finiteAt(double v, double& r) const {
  if (!vars_.empty()) vars_[0] = v;
  try {
    r = parser_->Eval();
  } catch (mu::ParserError&) {
    return false;
  }
  return std::isfinite(r);
}

double Expression::at(double v) const {
  if (!vars_.empty()) vars_[0] = v;
  double r;
  try {
    r = parser_->Eval();
  } catch (mu::ParserError& e) {
    throw NumericalError("expression '" + shortText(text_) + "': " + e.GetMsg());
  }
  // A value of the variable where the function is not defined: the expression itself
  // was checked when it was read, so this is a failure of the run at that value.
  if (!std::isfinite(r))
    throw NumericalError("expression '" + shortText(text_) + "' is not finite at " + exactNumber(v));
  return r;
}

double evaluate(const std::string& text, const ParameterSet& params) {
  Expression e(text, params);
  return e();
}

std::string nearestName(const std::string& name, const std::vector<std::string>& candidates) {
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  const std::string a = lower(name);
  std::string best;
  std::size_t bestD = std::string::npos;
  for (const auto& c : candidates) {
    const std::string b = lower(c);
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      std::swap(prev, cur);
    }
    if (prev[b.size()] < bestD) {
      bestD = prev[b.size()];
      best = c;
    }
  }
  // Accept suggestions within a third of the length (at least 2 edits).
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  return bestD <= limit ? best : std::string();
}

}  // namespace slidebeam
