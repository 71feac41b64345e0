// libFuzzer target for the scene loader: any XML text must either load or be rejected
// with an InputError; a crash, hang, sanitizer report or other exception is a bug.
// Build: cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DSLIDEBEAM_FUZZ=ON
// Run:   build-fuzz/tests/fuzz_scene_loader tests/fuzz/corpus -max_len=8192
#include <cstdint>
#include <string>

#include "core/errors.h"
#include "scene/standard_tags.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    slidebeam::Scene s = slidebeam::loadSceneText(text, "fuzz.xml", {}, slidebeam::allTags());
    // A loaded scene must also give a consistent initial state.
    (void)s.model.initialState();
  } catch (const slidebeam::InputError&) {
  }
  return 0;
}
