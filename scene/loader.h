// Scene loading: XML → Scene through one factory per tag (docs/architecture.md, "Scene layer").
#pragma once
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.h"
#include "scene/tag.h"

namespace slidebeam {

/// What a tag factory gets: the tag and the scene being built.
class SceneBuilder {
 public:
  SceneBuilder(Scene& scene) : scene_(scene) {}
  Scene& scene() { return scene_; }
  Model& model() { return scene_.model; }
  System& system() { return scene_.model.system(); }
  DofMap& dofs() { return scene_.model.system().dofs(); }

  /// The component named by attribute `attr` of `t`, of type T (InputError at the tag
  /// naming what was expected otherwise).
  template <class T>
  T& ref(const Tag& t, const std::string& attr, const std::string& expected) {
    const std::string n = t.str(attr);
    Component* c = scene_.model.find(n);
    if (!c) t.fail(attr, "no object named '" + n + "' is defined before this point" + suggestion(n));
    T* x = dynamic_cast<T*>(c);
    if (!x) t.fail(attr, "'" + n + "' is a " + c->typeName() + ", not a " + expected);
    return *x;
  }
  /// An object name for a new object: `name` if given, else a generated one.
  std::string newName(const Tag& t);
  /// Adds `n` beam elements to the model's count and fails at tag `t`, before anything is
  /// allocated, when the whole model would exceed 10 million elements (about 1 kB each
  /// in the solver: the message gives the estimate).
  void countElements(const Tag& t, double n);

 private:
  std::string suggestion(const std::string& n) const;
  Scene& scene_;
  int counter_ = 0;
  double elements_ = 0;
};

using TagFactory = std::function<void(const Tag&, SceneBuilder&)>;

class TagRegistry {
 public:
  void add(const std::string& tag, TagFactory f);
  /// A sensor kind, chosen by the presence of attribute `key` on a <sensor> tag.
  void addSensor(const std::string& key, TagFactory f);
  const TagFactory* find(const std::string& tag) const;
  std::vector<std::string> tags() const;
  const std::vector<std::pair<std::string, TagFactory>>& sensors() const { return sensors_; }

 private:
  std::map<std::string, TagFactory> tags_;
  std::vector<std::pair<std::string, TagFactory>> sensors_;
};

/// Parameter overrides from the command line, "name=value" (value: an expression).
using Overrides = std::vector<std::pair<std::string, std::string>>;

/// Loads and builds a scene; finalizes its System. Throws InputError.
Scene loadScene(const std::string& path, const Overrides& overrides, const TagRegistry& registry);
/// The same from XML text (file name used in messages only).
Scene loadSceneText(const std::string& text, const std::string& fileName, const Overrides& overrides,
                    const TagRegistry& registry);

}  // namespace slidebeam
