// Replays the scene-loader fuzzing regressions (tests/fuzz/regressions): each input must
// load or be rejected with an InputError, without crash or other exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "scene/standard_tags.h"
#include "tests/support/model_run.h"
#include "tests/support/scene_fixture.h"

namespace slidebeam {
namespace {

TEST(SceneFuzzRegressions, EveryInputLoadsOrIsRejectedCleanly) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("tests/fuzz/regressions"))) {
    std::ifstream f(e.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(f)), {});
    try {
      Scene s = loadSceneText(text, e.path().filename().string(), {}, allTags());
      State st = s.model.system().makeState(s.model.startTime());
      EXPECT_TRUE(st.z.allFinite()) << e.path();
    } catch (const InputError& x) {
      EXPECT_NE(std::string(x.what()).find(e.path().filename().string()), std::string::npos)
          << "error without location: " << x.what();
    }
    ++n;
  }
  EXPECT_GE(n, 6);
}

}  // namespace
}  // namespace slidebeam
