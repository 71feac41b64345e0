// One XML element of a scene, with typed, checked attribute access. Every attribute a
// factory asks about becomes "known"; finish() then rejects the rest with a suggestion.
// Every error names file, line, tag, object name and attribute:
//   file:line: <tag> 'name': attribute 'a': what is wrong
#pragma once
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/expression.h"
#include "core/time_function.h"

namespace tinyxml2 {
class XMLElement;
}

namespace slidebeam {

class Tag {
 public:
  Tag(const tinyxml2::XMLElement* e, std::string file, const ParameterSet& params);

  const std::string& tag() const { return tag_; }
  /// The `name` attribute, or "" (marks `name` as known).
  std::string id() const;
  int line() const;
  const std::string& file() const { return file_; }
  const ParameterSet& params() const { return params_; }

  bool has(const std::string& a) const;
  /// Required string attribute.
  std::string str(const std::string& a) const;
  std::string str(const std::string& a, const std::string& def) const;
  /// Numbers are expressions of parameters; they must be finite.
  double number(const std::string& a) const;
  double number(const std::string& a, double def) const;
  /// A number that must be > 0.
  double positive(const std::string& a) const;
  double positive(const std::string& a, double def) const;
  /// An integer-valued expression ≥ min.
  int integer(const std::string& a, int min) const;
  int integer(const std::string& a, int def, int min) const;
  /// 0/1 (any non-zero expression is true).
  bool flag(const std::string& a, bool def) const;
  /// A vector of `n` expressions separated by commas, or by blanks if there is no comma.
  std::vector<double> vector(const std::string& a, int n) const;
  std::vector<double> vector(const std::string& a, std::vector<double> def) const;
  /// Blank-separated words.
  std::vector<std::string> words(const std::string& a) const;
  /// Blank-separated names, each one of `valid` (with a suggestion otherwise); all of
  /// `valid` when the attribute is absent.
  std::vector<std::string> fields(const std::string& a, const std::vector<std::string>& valid) const;
  /// One of `choices`.
  std::string choice(const std::string& a, const std::vector<std::string>& choices, const std::string& def) const;
  /// An expression of `vars` (e.g. {"t"} or {"xi"}), compiled and checked.
  std::shared_ptr<Expression> expression(const std::string& a, const std::vector<std::string>& vars) const;
  /// A time function from `value`-like attribute a, with optional explicit derivative
  /// attributes (`vel`, `acc`); nullptr if a is absent.
  TimeFunctionPtr timeFunction(const std::string& a, const std::string& vel = "", const std::string& acc = "") const;

  /// The child elements; a tag that asks for them takes children (see finish()).
  std::vector<Tag> children() const;
  /// Throws InputError located at this tag; `attr` may be empty.
  [[noreturn]] void fail(const std::string& attr, const std::string& what) const;
  /// Rejects what the factory did not read: attributes it never asked about, child
  /// elements when it never asked for children(), and any text that is not blank.
  void finish() const;

 private:
  const char* raw(const std::string& a) const;
  const tinyxml2::XMLElement* e_;
  std::string file_, tag_;
  const ParameterSet& params_;
  mutable std::set<std::string> known_;
  mutable bool childrenRead_ = false;
};

}  // namespace slidebeam
