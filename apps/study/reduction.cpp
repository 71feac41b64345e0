#include "apps/study/reduction.h"

#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "core/errors.h"
#include "core/expression.h"
#include "output/csv_reader.h"

namespace slidebeam::study {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A value: a number or a time series (one entry per sensors.csv row).
struct Value {
  bool series = false;
  double s = 0;
  std::vector<double> v;
};

using Unary = std::function<double(double)>;
const std::map<std::string, Unary>& elementwise() {
  static const std::map<std::string, Unary> f{
      {"abs", [](double x) { return std::abs(x); }}, {"sqrt", [](double x) { return std::sqrt(x); }},
      {"exp", [](double x) { return std::exp(x); }}, {"log", [](double x) { return std::log(x); }},
      {"sin", [](double x) { return std::sin(x); }}, {"cos", [](double x) { return std::cos(x); }}};
  return f;
}
const std::vector<std::string> kReducing{"max", "min", "mean", "rms", "first", "last"};

}  // namespace

struct Reduction::Node {
  enum class Kind { Number, Column, Unary, Binary, Negate, Reduce, At } kind;
  double number = 0;
  std::string name;  // column, function or operator
  std::vector<std::unique_ptr<Node>> args;
  bool series = false;  // the type, settled at parse time

  Value eval(const SensorTable& t) const {
    switch (kind) {
      case Kind::Number: return {false, number, {}};
      case Kind::Column: return {true, 0, t.column(name)};
      case Kind::Negate: {
        Value a = args[0]->eval(t);
        a.s = -a.s;
        for (double& x : a.v) x = -x;
        return a;
      }
      case Kind::Unary: {
        Value a = args[0]->eval(t);
        const Unary& f = elementwise().at(name);
        a.s = f(a.s);
        for (double& x : a.v) x = f(x);
        return a;
      }
      case Kind::Binary: {
        const Value a = args[0]->eval(t), b = args[1]->eval(t);
        auto op = [&](double x, double y) {
          switch (name[0]) {
            case '+': return x + y;
            case '-': return x - y;
            case '*': return x * y;
            case '/': return x / y;
            default: return std::pow(x, y);
          }
        };
        if (!a.series && !b.series) return {false, op(a.s, b.s), {}};
        const std::size_t n = a.series ? a.v.size() : b.v.size();
        Value r{true, 0, std::vector<double>(n)};
        for (std::size_t i = 0; i < n; ++i) r.v[i] = op(a.series ? a.v[i] : a.s, b.series ? b.v[i] : b.s);
        return r;
      }
      case Kind::Reduce: {
        const Value a = args[0]->eval(t);
        if (!a.series) return a;
        std::vector<double> x;
        for (double e : a.v)
          if (!std::isnan(e)) x.push_back(e);
        if (x.empty()) return {false, kNaN, {}};
        double r = 0;
        if (name == "max")
          r = *std::max_element(x.begin(), x.end());
        else if (name == "min")
          r = *std::min_element(x.begin(), x.end());
        else if (name == "first")
          r = x.front();
        else if (name == "last")
          r = x.back();
        else {
          for (double e : x) r += name == "rms" ? e * e : e;
          r /= static_cast<double>(x.size());
          if (name == "rms") r = std::sqrt(r);
        }
        return {false, r, {}};
      }
      case Kind::At: {
        const double when = args[0]->eval(t).s;
        const Value a = args[1]->eval(t);
        if (!a.series) return a;
        const std::vector<double>& ts = t.t();
        for (std::size_t i = 0; i + 1 < ts.size(); ++i)
          if (ts[i] <= when && when <= ts[i + 1]) {
            const double w = ts[i + 1] > ts[i] ? (when - ts[i]) / (ts[i + 1] - ts[i]) : 0.0;
            return {false, a.v[i] + w * (a.v[i + 1] - a.v[i]), {}};
          }
        if (ts.size() == 1 && ts[0] == when) return {false, a.v[0], {}};
        return {false, kNaN, {}};
      }
    }
    return {false, kNaN, {}};
  }
};

namespace {

// Recursive descent over the reduction grammar:
//   expr := term (('+' | '-') term)*     term := unary (('*' | '/') unary)*
//   unary := '-' unary | power           power := primary ('^' unary)?
//   primary := number | name | name '(' expr [',' expr] ')' | '(' expr ')'
class Parser {
 public:
  using Node = Reduction::Node;
  Parser(const std::string& text, const std::vector<std::string>& columns, std::string where)
      : s_(text), columns_(columns), where_(std::move(where)) {}

  std::unique_ptr<Node> parse() {
    auto n = expr();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + s_.substr(i_, 1) + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(where_ + ": " + what + " (at character " + std::to_string(i_ + 1) + ")");
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  static std::unique_ptr<Node> make(Node::Kind k, bool series) {
    auto n = std::make_unique<Node>();
    n->kind = k;
    n->series = series;
    return n;
  }
  std::unique_ptr<Node> binary(char op, std::unique_ptr<Node> a, std::unique_ptr<Node> b) {
    auto n = make(Node::Kind::Binary, a->series || b->series);
    n->name = std::string(1, op);
    n->args.push_back(std::move(a));
    n->args.push_back(std::move(b));
    return n;
  }
  std::unique_ptr<Node> expr() {
    auto a = term();
    for (;;) {
      if (eat('+'))
        a = binary('+', std::move(a), term());
      else if (eat('-'))
        a = binary('-', std::move(a), term());
      else
        return a;
    }
  }
  std::unique_ptr<Node> term() {
    auto a = unary();
    for (;;) {
      if (eat('*'))
        a = binary('*', std::move(a), unary());
      else if (eat('/'))
        a = binary('/', std::move(a), unary());
      else
        return a;
    }
  }
  // A minus binds less tightly than a power: -x^2 = -(x^2).
  std::unique_ptr<Node> unary() {
    if (eat('-')) {
      auto a = unary();
      auto n = make(Node::Kind::Negate, a->series);
      n->args.push_back(std::move(a));
      return n;
    }
    return power();
  }
  std::unique_ptr<Node> power() {
    auto a = primary();
    if (eat('^')) return binary('^', std::move(a), unary());
    return a;
  }
  std::unique_ptr<Node> primary() {
    skip();
    if (i_ >= s_.size()) fail("the expression ends too early");
    if (eat('(')) {
      auto a = expr();
      if (!eat(')')) fail("missing ')'");
      return a;
    }
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* b = s_.c_str() + i_;
      char* e = nullptr;
      const double v = std::strtod(b, &e);
      if (e == b) fail("not a number");
      i_ += static_cast<std::size_t>(e - b);
      auto n = make(Node::Kind::Number, false);
      n->number = v;
      return n;
    }
    if (!(std::isalpha(static_cast<unsigned char>(c)) || c == '_')) fail("unexpected '" + std::string(1, c) + "'");
    const std::size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == '.')) ++i_;
    const std::string name = s_.substr(b, i_ - b);
    if (eat('(')) return call(name);
    if (name == "t" || std::find(columns_.begin(), columns_.end(), name) != columns_.end()) {
      auto n = make(Node::Kind::Column, true);
      n->name = name;
      return n;
    }
    const std::string near = nearestName(name, columns_);
    i_ = b;
    fail("no sensor column '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  std::unique_ptr<Node> call(const std::string& f) {
    std::vector<std::unique_ptr<Node>> args;
    args.push_back(expr());
    while (eat(',')) args.push_back(expr());
    if (!eat(')')) fail("missing ')' after the arguments of " + f + "()");
    const bool reducing = std::find(kReducing.begin(), kReducing.end(), f) != kReducing.end();
    if (f == "at") {
      if (args.size() != 2) fail("at() takes a time and a series: at(2.5, tip.u2)");
      if (args[0]->series) fail("the time of at() must be a number");
      auto n = make(Node::Kind::At, false);
      n->name = f;
      n->args = std::move(args);
      return n;
    }
    if (args.size() != 1) fail(f + "() takes one argument");
    if (reducing) {
      auto n = make(Node::Kind::Reduce, false);
      n->name = f;
      n->args = std::move(args);
      return n;
    }
    if (elementwise().count(f)) {
      auto n = make(Node::Kind::Unary, args[0]->series);
      n->name = f;
      n->args = std::move(args);
      return n;
    }
    fail("unknown function " + f + "() (use max, min, mean, rms, first, last, at, abs, sqrt, exp, log, sin, cos)");
  }

  const std::string& s_;
  const std::vector<std::string>& columns_;
  std::string where_;
  std::size_t i_ = 0;
};

}  // namespace

Reduction::Reduction(std::string name, std::string text, const std::vector<std::string>& columns)
    : name_(std::move(name)), text_(std::move(text)) {
  const std::string where = "--reduce " + name_ + "=" + text_;
  root_ = Parser(text_, columns, where).parse();
  if (root_->series)
    throw InputError(where + ": the result is a time series, not a number; reduce it with max(), min(), mean(), " +
                     "rms(), first(), last() or at(time, ...)");
}

Reduction::~Reduction() = default;
Reduction::Reduction(Reduction&&) noexcept = default;

double Reduction::evaluate(const SensorTable& sensors) const {
  if (sensors.rows() == 0) return kNaN;
  return root_->eval(sensors).s;
}

SensorTable readSensorsCsv(const std::string& path) {
  const CsvTable c = readCsvTable(path);  // a torn last row (an interrupted run) is left out
  if (c.header.empty() || c.header[0] != "t") throw InputError(path + ": the first column is not t");
  SensorTable t(std::vector<std::string>(c.header.begin() + 1, c.header.end()));
  for (const auto& r : c.rows) t.addRow(r[0], std::vector<double>(r.begin() + 1, r.end()));
  return t;
}

}  // namespace slidebeam::study
