#include "scene/tag.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace slidebeam {

Tag::Tag(const tinyxml2::XMLElement* e, std::string file, const ParameterSet& params)
    : e_(e), file_(std::move(file)), tag_(e->Name()), params_(params) {}

int Tag::line() const { return e_->GetLineNum(); }

const char* Tag::raw(const std::string& a) const {
  known_.insert(a);
  return e_->Attribute(a.c_str());
}

std::string Tag::id() const {
  const char* v = raw("name");
  return v ? v : "";
}

void Tag::fail(const std::string& attr, const std::string& what) const {
  std::ostringstream os;
  os << file_ << ":" << line() << ": <" << tag_ << ">";
  const char* n = e_->Attribute("name");
  if (n) os << " '" << n << "'";
  os << ": ";
  if (!attr.empty()) os << "attribute '" << attr << "': ";
  os << what;
  throw InputError::atLocation(os.str());
}

bool Tag::has(const std::string& a) const { return raw(a) != nullptr; }

std::string Tag::str(const std::string& a) const {
  const char* v = raw(a);
  if (!v) {
    // A misspelt attribute is the usual cause: point at the closest unknown one.
    std::vector<std::string> unknown;
    for (const tinyxml2::XMLAttribute* at = e_->FirstAttribute(); at; at = at->Next())
      if (!known_.count(at->Name())) unknown.push_back(at->Name());
    const std::string near = nearestName(a, unknown);
    fail(a, "required attribute is missing" + (near.empty() ? "" : " (is '" + near + "' a misspelling?)"));
  }
  return v;
}

std::string Tag::str(const std::string& a, const std::string& def) const {
  const char* v = raw(a);
  return v ? v : def;
}

double Tag::number(const std::string& a) const {
  const std::string text = str(a);
  try {
    return evaluate(text, params_);
  } catch (const InputError& e) {
    fail(a, e.what());
  }
}

double Tag::number(const std::string& a, double def) const { return has(a) ? number(a) : def; }

double Tag::positive(const std::string& a) const {
  const double v = number(a);
  if (!(v > 0)) fail(a, "must be positive (got " + std::to_string(v) + ")");
  return v;
}

double Tag::positive(const std::string& a, double def) const { return has(a) ? positive(a) : def; }

int Tag::integer(const std::string& a, int min) const {
  const double v = number(a);
  if (std::abs(v - std::round(v)) > 1e-9 || std::abs(v) > 1e9) fail(a, "must be an integer (got " + str(a) + ")");
  const int i = static_cast<int>(std::lround(v));
  if (i < min) fail(a, "must be at least " + std::to_string(min) + " (got " + std::to_string(i) + ")");
  return i;
}

int Tag::integer(const std::string& a, int def, int min) const { return has(a) ? integer(a, min) : def; }

bool Tag::flag(const std::string& a, bool def) const { return has(a) ? number(a) != 0.0 : def; }

namespace {
std::vector<std::string> splitVector(const std::string& s) {
  std::vector<std::string> parts;
  const char sep = s.find(',') != std::string::npos ? ',' : ' ';
  std::string cur;
  std::istringstream is(s);
  if (sep == ',') {
    while (std::getline(is, cur, ',')) parts.push_back(cur);
  } else {
    while (is >> cur) parts.push_back(cur);
  }
  return parts;
}
}  // namespace

std::vector<double> Tag::vector(const std::string& a, int n) const {
  const auto parts = splitVector(str(a));
  if (static_cast<int>(parts.size()) != n)
    fail(a, "needs " + std::to_string(n) + " components (got " + std::to_string(parts.size()) + ")");
  std::vector<double> v;
  for (const auto& p : parts) {
    try {
      v.push_back(evaluate(p, params_));
    } catch (const InputError& e) {
      fail(a, e.what());
    }
  }
  return v;
}

std::vector<double> Tag::vector(const std::string& a, std::vector<double> def) const {
  return has(a) ? vector(a, static_cast<int>(def.size())) : def;
}

std::vector<std::string> Tag::words(const std::string& a) const {
  std::istringstream is(str(a));
  std::vector<std::string> w;
  std::string s;
  while (is >> s) w.push_back(s);
  if (w.empty()) fail(a, "is empty");
  return w;
}

std::vector<std::string> Tag::fields(const std::string& a, const std::vector<std::string>& valid) const {
  if (!has(a)) return valid;
  auto f = words(a);
  for (const auto& x : f)
    if (std::find(valid.begin(), valid.end(), x) == valid.end()) {
      const std::string near = nearestName(x, valid);
      fail(a, "unknown field '" + x + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
  return f;
}

std::string Tag::choice(const std::string& a, const std::vector<std::string>& choices, const std::string& def) const {
  const std::string v = str(a, def);
  for (const auto& c : choices)
    if (c == v) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  const std::string near = nearestName(v, choices);
  fail(a, "'" + v + "' is not one of " + list + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

std::shared_ptr<Expression> Tag::expression(const std::string& a, const std::vector<std::string>& vars) const {
  const std::string text = str(a);
  try {
    return std::make_shared<Expression>(text, params_, vars);
  } catch (const InputError& e) {
    fail(a, e.what());
  }
}

TimeFunctionPtr Tag::timeFunction(const std::string& a, const std::string& vel, const std::string& acc) const {
  if (!has(a)) return nullptr;
  try {
    auto f = std::make_shared<ExpressionFunction>(str(a), params_, vel.empty() ? "" : str(vel, ""),
                                                  acc.empty() ? "" : str(acc, ""));
    f->eval(0.0);  // fail early on expressions that are not finite at the start
    return f;
  } catch (const Error& e) {
    fail(a, e.what());
  }
}

std::vector<Tag> Tag::children() const {
  childrenRead_ = true;
  std::vector<Tag> c;
  for (const tinyxml2::XMLElement* x = e_->FirstChildElement(); x; x = x->NextSiblingElement())
    c.emplace_back(x, file_, params_);
  return c;
}

void Tag::finish() const {
  std::vector<std::string> known(known_.begin(), known_.end());
  for (const tinyxml2::XMLAttribute* at = e_->FirstAttribute(); at; at = at->Next()) {
    if (known_.count(at->Name())) continue;
    const std::string near = nearestName(at->Name(), known);
    fail(at->Name(), std::string("unknown attribute") + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
  if (!childrenRead_)
    if (const tinyxml2::XMLElement* x = e_->FirstChildElement())
      Tag(x, file_, params_).fail("", "<" + tag_ + "> takes no child elements");
  for (const tinyxml2::XMLNode* n = e_->FirstChild(); n; n = n->NextSibling())
    if (const tinyxml2::XMLText* text = n->ToText()) {
      const std::string v = text->Value();
      if (v.find_first_not_of(" \t\r\n") != std::string::npos)
        fail("", "text inside <" + tag_ + "> has no meaning ('" + shortText(v) + "'); values are attributes");
    }
}

}  // namespace slidebeam
