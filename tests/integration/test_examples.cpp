// The C++ API examples (examples/) give the same sensors as their XML scenes: the scene
// layer builds a Model exactly as the examples do. The examples write the scenes' time
// functions as the same expressions, so the runs are identical and the only difference
// is sensors.csv's rounding to 12 significant digits. (Written as C++ lambdas instead,
// the functions differ from muparser's in the last bit, which modified Newton's
// tolerance of 1e-10 turns into differences of about 1e-9 after a few hundred steps.)
#include <gtest/gtest.h>

#include <cmath>

#include "examples/examples.h"
#include "tests/support/model_run.h"

namespace slidebeam {
namespace {

// Every value of the XML run equals the API run's to sensors.csv's 12 digits.
void expectSameSensors(Model& api, const std::string& scene, const Overrides& o) {
  const RunResult r = api.run();
  ASSERT_TRUE(r.ok()) << r.reason;
  const test::Csv xml = test::runModel(scene, o);
  ASSERT_EQ(r.sensors.columns().size() + 1, xml.header.size());
  ASSERT_EQ(r.sensors.rows(), xml.size());
  for (const std::string& col : xml.header) {
    const std::vector<double> a = r.sensors.column(col), b = xml.col(col);
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::isnan(b[i])) {
        EXPECT_TRUE(std::isnan(a[i])) << col << " row " << i;
        continue;
      }
      ASSERT_NEAR(a[i], b[i], 5e-12 * std::abs(b[i]) + 1e-300) << col << " row " << i;
    }
  }
}

TEST(Examples, SlidingSpaghettiEqualsItsScene) {
  examples::SpaghettiParameters p;
  p.nIn = 4;
  p.nOut = 20;
  p.tEnd = 0.5;
  Model m = examples::slidingSpaghetti(p);
  expectSameSensors(m, "models/paper/sliding_spaghetti.xml", {{"n_in", "4"}, {"n_out", "20"}, {"tEnd", "0.5"}});
}

TEST(Examples, SpinUpEqualsItsScene) {
  examples::SpinUpParameters p;
  p.n = 8;
  p.tEnd = 3;
  Model m = examples::spinUp(p);
  expectSameSensors(m, "models/benchmarks/spin_up.xml", {{"n", "8"}, {"tEnd", "3"}});
}

TEST(Examples, VehicleBridgeEqualsItsScene) {
  examples::VehicleBridgeParameters p;
  p.n = 16;
  Model m = examples::vehicleBridge(p);
  expectSameSensors(m, "models/demos/vehicle_bridge.xml", {{"n", "16"}});
}

}  // namespace
}  // namespace slidebeam
