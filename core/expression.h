// Scalar expressions of scene parameters, evaluated with muparser.
// Scenes may write any number as an expression of parameters and the constant `pi`;
// time functions are expressions of `t`, initial fields expressions of `xi`.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mu {
class Parser;
}

namespace slidebeam {

/// Named numeric parameters in definition order. Later definitions may use earlier ones.
class ParameterSet {
 public:
  /// Defines (or redefines) `name`. Throws InputError for an invalid name.
  void set(const std::string& name, double value);
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  double get(const std::string& name) const;
  const std::map<std::string, double>& values() const { return values_; }

 private:
  std::map<std::string, double> values_;
};

/// A compiled expression with named free variables (e.g. `t` or `xi`).
/// Throws InputError (message without location) when the text does not parse or uses
/// names that are neither parameters nor variables. Not thread-safe: one instance per user.
class Expression {
 public:
  Expression(const std::string& text, const ParameterSet& params, const std::vector<std::string>& variables = {});
  ~Expression();
  Expression(const Expression&) = delete;
  Expression& operator=(const Expression&) = delete;

  /// Evaluates with the variables set to `values` (same order as in the constructor).
  /// Throws InputError if the result is not finite.
  double operator()(const std::vector<double>& values = {}) const;
  /// Fast path for one variable (ignored by expressions without variables). Throws
  /// NumericalError where the value is not finite.
  double at(double v) const;
  /// The same without throwing: false where the expression is not defined (not finite).
  bool finiteAt(double v, double& r) const;
  const std::string& text() const { return text_; }
  /// True when the text references variable number `i`.
  bool uses(std::size_t i) const { return uses_.at(i); }

 private:
  std::string text_;
  std::unique_ptr<mu::Parser> parser_;
  mutable std::vector<double> vars_;
  std::vector<bool> uses_;
};

/// Evaluates a constant expression of parameters. Throws InputError on failure.
double evaluate(const std::string& text, const ParameterSet& params);

/// Name suggestion helper: the candidate with the smallest edit distance, or "" if none
/// is close enough to be useful.
std::string nearestName(const std::string& name, const std::vector<std::string>& candidates);
/// A number for messages, with as many digits as it takes to tell it from its
/// neighbours (shortest round-trip form, up to 17 significant digits).
std::string exactNumber(double x);
/// `text` for messages: long texts are cut to 100 characters with their length.
std::string shortText(const std::string& text);

}  // namespace slidebeam
