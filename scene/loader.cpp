#include "scene/loader.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/errors.h"

namespace slidebeam {

std::string SceneBuilder::newName(const Tag& t) {
  std::string n = t.id();
  if (!n.empty()) {
    if (scene_.model.find(n)) t.fail("name", "the name '" + n + "' is already used by another object");
  } else {
    n = t.tag() + "#" + std::to_string(++counter_);
  }
  scene_.model.setSource(n, t.file() + ":" + std::to_string(t.line()) + ": <" + t.tag() + ">");
  return n;
}

void SceneBuilder::countElements(const Tag& t, double n) {
  constexpr double kMaxModelElements = 1e7;
  elements_ += n;
  if (elements_ > kMaxModelElements) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the model would have %.4g elements (about %.3g GB in the solver); at most %.0e",
                  elements_, elements_ * 1e3 / 1e9, kMaxModelElements);
    t.fail("", buf);
  }
}

std::string SceneBuilder::suggestion(const std::string& n) const {
  std::vector<std::string> names;
  for (const auto& c : scene_.model.system().components()) names.push_back(c->name());
  const std::string near = nearestName(n, names);
  return near.empty() ? "" : " (did you mean '" + near + "'?)";
}

void TagRegistry::add(const std::string& tag, TagFactory f) { tags_[tag] = std::move(f); }
void TagRegistry::addSensor(const std::string& key, TagFactory f) { sensors_.emplace_back(key, std::move(f)); }

const TagFactory* TagRegistry::find(const std::string& tag) const {
  auto it = tags_.find(tag);
  return it == tags_.end() ? nullptr : &it->second;
}

std::vector<std::string> TagRegistry::tags() const {
  std::vector<std::string> t;
  for (const auto& kv : tags_) t.push_back(kv.first);
  t.push_back("parameter");
  t.push_back("sensor");
  return t;
}

namespace {

constexpr int kMaxAttributes = 200;

// Sensor names name the sensors.csv columns <sensor>.<component>: no separators.
void checkSensorName(const Tag& t) {
  for (unsigned char c : t.id())
    if (!(std::isalnum(c) || c == '_' || c == '-'))
      t.fail("name", "a sensor name may contain letters, digits, '_' and '-' only (it names sensors.csv columns)");
}

void sensorTag(const Tag& t, SceneBuilder& b, const TagRegistry& reg) {
  for (const auto& [key, f] : reg.sensors())
    if (t.has(key)) {
      if (t.id().empty()) t.fail("name", "a sensor needs a name (it names the sensors.csv columns)");
      checkSensorName(t);
      for (const auto& s : b.model().sensors())
        if (s->name() == t.id()) t.fail("name", "another sensor is already named '" + t.id() + "'");
      f(t, b);
      return;
    }
  std::string keys;
  for (const auto& kv : reg.sensors()) keys += (keys.empty() ? "" : ", ") + kv.first;
  t.fail("", "a sensor needs one of the attributes " + keys);
}

// A character XML 1.0 allows (its production Char): tab, newline, carriage return and
// everything from U+0020 except surrogates and U+FFFE/U+FFFF.
bool xmlChar(unsigned long c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
         (c >= 0x10000 && c <= 0x10FFFF);
}

[[noreturn]] void failAt(const std::string& file, int line, const std::string& what) {
  throw InputError::atLocation(file + ":" + std::to_string(line) + ": " + what);
}

// What tinyxml2 would accept but get wrong, checked on the raw text before parsing:
// - it checks each new attribute against the element's others, which is quadratic:
//   count them (outside quotes, per start tag) and refuse floods;
// - a character that XML forbids, raw (a NUL byte ends the text early) or as a
//   reference (`&#0;` is decoded into a NUL that silently cuts the attribute).
void checkRawText(const std::string& text, const std::string& file) {
  int line = 1, inTag = 0, attrs = 0, tagLine = 1;
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && !xmlChar(u)) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02X", u);
      failAt(file, line, std::string("the control character ") + code + " is not allowed in XML");
    }
    if (c == '&' && i + 2 < text.size() && text[i + 1] == '#') {
      const bool hex = text[i + 2] == 'x';
      const char* begin = text.c_str() + i + (hex ? 3 : 2);
      char* end = nullptr;
      const unsigned long v = std::strtoul(begin, &end, hex ? 16 : 10);
      if (end == begin || *end != ';' || !xmlChar(v))
        failAt(file, line,
               "the character reference '" + text.substr(i, std::min<std::size_t>(12, end - text.c_str() - i + 1)) +
                   "' is not a character XML allows");
    }
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '<') {
      // Comments, declarations and processing instructions hold no attributes.
      inTag = i + 1 < text.size() && text[i + 1] != '!' && text[i + 1] != '?';
      attrs = 0;
      tagLine = line;
    } else if (c == '>') {
      inTag = 0;
    } else if (inTag && (c == '"' || c == '\'')) {
      quote = c;
    } else if (inTag && c == '=' && ++attrs > kMaxAttributes) {
      failAt(file, tagLine, "more than " + std::to_string(kMaxAttributes) + " attributes on one element");
    }
  }
}

Scene build(tinyxml2::XMLDocument& doc, const std::string& file, const Overrides& overrides, const TagRegistry& reg) {
  Scene scene;
  scene.file = file;
  scene.stem = std::filesystem::path(file).stem().string();
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "scene")
    failAt(file, root ? root->GetLineNum() : 1, "the root element must be <scene>");
  if (const tinyxml2::XMLElement* second = root->NextSiblingElement())
    failAt(file, second->GetLineNum(),
           "<" + std::string(second->Name()) + "> after </scene>: a scene file holds one <scene> element");
  {
    Tag rt(root, file, scene.params);
    scene.name = rt.str("name", scene.stem);
    (void)rt.children();  // the scene's children are read below
    rt.finish();
  }
  // Pass 1: parameters in order, with overrides replacing their values.
  std::map<std::string, std::string> over(overrides.begin(), overrides.end());
  std::set<std::string> used;
  for (const tinyxml2::XMLElement* e = root->FirstChildElement("parameter"); e;
       e = e->NextSiblingElement("parameter")) {
    Tag t(e, file, scene.params);
    const std::string n = t.str("name");
    std::string text = t.str("value");
    if (auto it = over.find(n); it != over.end()) {
      text = it->second;
      used.insert(n);
    }
    double v;
    try {
      v = evaluate(text, scene.params);
    } catch (const InputError& ex) {
      t.fail(over.count(n) ? "value (from --set)" : "value", ex.what());
    }
    if (scene.params.has(n)) t.fail("name", "parameter '" + n + "' is defined twice");
    try {
      scene.params.set(n, v);
    } catch (const InputError& ex) {
      t.fail("name", ex.what());
    }
    t.finish();
  }
  for (const auto& [n, v] : overrides)
    if (!used.count(n)) {
      std::vector<std::string> names;
      for (const auto& kv : scene.params.values()) names.push_back(kv.first);
      const std::string near = nearestName(n, names);
      throw InputError(file + ": --set " + n + "=" + v + ": the scene has no parameter '" + n + "'" +
                       (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
  // Pass 2: everything else, in document order.
  SceneBuilder b(scene);
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name == "parameter") continue;
    Tag t(e, file, scene.params);
    const TagFactory* f = reg.find(name);
    if (name != "sensor" && !f) {
      const std::string near = nearestName(name, reg.tags());
      t.fail("", "unknown element <" + name + ">" + (near.empty() ? "" : " (did you mean <" + near + ">?)"));
    }
    // Errors raised by the objects themselves get this tag's location.
    try {
      if (name == "sensor")
        sensorTag(t, b, reg);
      else
        (*f)(t, b);
    } catch (const InputError& ex) {
      if (ex.located()) throw;
      t.fail("", ex.what());
    } catch (const Error& ex) {  // e.g. a function that is not finite where it is evaluated
      t.fail("", ex.what());
    }
    t.finish();
  }
  if (scene.model.analyses().empty())
    throw InputError(file + ": the scene has no analysis; add <static .../> and/or <dynamic .../>");
  try {
    scene.model.finalize();  // errors of components come back with their element's line
  } catch (const InputError& ex) {
    if (ex.located()) throw;
    throw InputError(file + ": " + ex.what());
  }
  return scene;
}

}  // namespace

Scene loadSceneText(const std::string& text, const std::string& fileName, const Overrides& overrides,
                    const TagRegistry& registry) {
  checkRawText(text, fileName);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    failAt(fileName, doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorStr());
  return build(doc, fileName, overrides, registry);
}

Scene loadScene(const std::string& path, const Overrides& overrides, const TagRegistry& registry) {
  // A scene is a regular file of sensible size: a directory, a device (/dev/zero) or a
  // pipe would be read without end.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw InputError(path + ": cannot open the scene file (no such file)");
  if (std::filesystem::is_directory(st)) throw InputError(path + ": is a directory, not a scene file");
  if (!std::filesystem::is_regular_file(st)) throw InputError(path + ": is not a regular file");
  constexpr std::uintmax_t kMaxSceneBytes = 64u << 20;
  if (std::filesystem::file_size(path, ec) > kMaxSceneBytes)
    throw InputError(path + ": the scene file is larger than 64 MiB");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot open the scene file");
  std::stringstream ss;
  ss << f.rdbuf();
  return loadSceneText(ss.str(), path, overrides, registry);
}

}  // namespace slidebeam
